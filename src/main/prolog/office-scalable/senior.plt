% plunit tests for senior.P (fixture: the thesis's person_facts.P)
:- begin_tests(senior, [setup(thesis_persons)]).

thesis_persons :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)).

test(rank_director, [true(R == 2), nondet]) :- senior:rank(ali, R).
test(rank_res_scientist, [true(R == 4), nondet]) :- senior:rank(park, R).
test(rank_senior_director, [true(S == ali), nondet]) :- senior:rank_senior(lee, ali, S).
test(rank_same_sr, [nondet]) :- senior:rank_same(kim, lee).
test(date_senior, [true(S == lee), nondet]) :- senior:date_senior(kim, lee, S).
test(senior_by_rank, [true(S == ali), nondet]) :- senior:senior(ali, lee, S).
test(senior_by_date, [true(S == lee), nondet]) :- senior:senior(kim, lee, S).
test(senior_same_rank_and_date_first_come,
     [S == twin2, cleanup(thesis_persons)]) :-
    assertz(person_facts:person(twin1,'T. One','Res. Scientist',200101,8410,'Present')),
    assertz(person_facts:person(twin2,'T. Two','Res. Scientist',200101,8410,'Present')),
    senior:senior(twin2, twin1, S).
test(unknown_person_fails, [fail]) :- senior:senior(ali, nobody, _).

:- end_tests(senior).
