% plunit tests for lib/kbh_words.pl
:- begin_tests(kbh_words).

test(one, T == "reason") :- kbh_words:and_list(["reason"], T).
test(two, T == "a, and b") :- kbh_words:and_list([a, b], T).
test(three, T == "a, b, and c") :- kbh_words:and_list([a, b, c], T).
test(short_list_in_full, T == 'kim, lee') :- kbh_words:listed([kim, lee], T).
test(long_list_cut_at_twenty, T == Expected) :-
    numlist(1, 1025, Ns),
    kbh_words:listed(Ns, T),
    numlist(1, 20, First), atomic_list_concat(First, ', ', Shown),
    atom_concat(Shown, ' and 1,005 more', Expected).

:- end_tests(kbh_words).
