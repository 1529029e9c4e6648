% plunit tests for sort_by_senior.P
:- begin_tests(sort_by_senior, [setup(thesis_persons)]).

thesis_persons :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)).

test(case2_seniority, [true(L == [ali,lee,kim,park,smith]), nondet]) :-
    sort_by_senior:sort_by_senior([ali,kim,lee,park,smith], L).
test(reverse_input, [true(L == [ali,lee,kim,park,smith]), nondet]) :-
    sort_by_senior:sort_by_senior([smith,park,kim,lee,ali], L).
test(empty, [true(L == []), nondet]) :- sort_by_senior:sort_by_senior([], L).
test(equal_persons_keep_input_order, [L == [t2,ali,t1], cleanup(thesis_persons), nondet]) :-
    assertz(person_facts:person(t1,'T. One','Director',200404,8406,'Present')),
    assertz(person_facts:person(t2,'T. Two','Director',200404,8406,'Present')),
    sort_by_senior:sort_by_senior([t2,ali,t1], L).

:- end_tests(sort_by_senior).
