% plunit tests for lib/kbh_lists.pl
:- begin_tests(kbh_lists).

test(first_occurrence_kept, L == [lee,ali,kim,park,smith]) :-
    kbh_lists:remove_duplicates([lee,ali,kim,lee,park,smith], L).
test(empty, L == []) :- kbh_lists:remove_duplicates([], L).
test(numbers, L == [8408,8406,8410]) :-
    kbh_lists:remove_duplicates([8408,8406,8408,8410,8410], L).
% compared with ==: 1 and 1.0 differ, f(X) and f(Y) differ, f(X) twice is one
test(strict_equality, L == [1, 1.0, f(X), f(Y)]) :-
    kbh_lists:remove_duplicates([1, 1.0, f(X), 1, f(Y), f(X)], L).
% the order of first occurrences on a long list with many repeats, as the
% linear scan against the elements seen so far (the first version) gave it
test(long_list_same_as_scan, L == Expected) :-
    numlist(1, 3000, Ns),
    findall(A, ( member(N, Ns), I is (N * 7919) mod 701, atom_number(A0, I), atom_concat(s, A0, A) ), Xs),
    scan_dedup(Xs, [], Expected),
    kbh_lists:remove_duplicates(Xs, L).

scan_dedup([], _, []).
scan_dedup([X|Xs], Seen, Set) :-
    (   memberchk(X, Seen) -> Set = Set1 ; Set = [X|Set1] ),
    scan_dedup(Xs, [X|Seen], Set1).

:- end_tests(kbh_lists).
