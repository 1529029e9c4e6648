% plunit tests for distance_nearer.P (rooms 8406 < 8408 < 8410 from the desk)
:- begin_tests(distance_nearer, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

test(room_no, [true(R == 8408), nondet]) :- distance_nearer:room_no(kim, R).
test(nearer_first, [true(N == ali), nondet]) :- distance_nearer:distance_nearer(ali, park, N).
test(nearer_second, [true(N == ali), nondet]) :- distance_nearer:distance_nearer(park, ali, N).
test(same_room_neither, [fail]) :- distance_nearer:distance_nearer(park, smith, _).
test(unknown_room_fails, [fail, cleanup(fixture)]) :-
    retract(room_facts:room(8410)),
    distance_nearer:distance_nearer(ali, park, _).

:- end_tests(distance_nearer).
