% plunit tests for kbh_lists.P
:- begin_tests(kbh_lists).

test(first_occurrence_kept, L == [lee,ali,kim,park,smith]) :-
    kbh_lists:remove_duplicates([lee,ali,kim,lee,park,smith], L).
test(empty, L == []) :- kbh_lists:remove_duplicates([], L).
test(numbers, L == [8408,8406,8410]) :-
    kbh_lists:remove_duplicates([8408,8406,8408,8410,8410], L).

:- end_tests(kbh_lists).
