% plunit tests for sort_by_distance.P
:- begin_tests(sort_by_distance, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

test(nearest_first_same_room_together_in_input_order,
     [true(L == [ali,lee,kim,smith,park]), nondet]) :-
    sort_by_distance:sort_by_distance([smith,lee,park,ali,kim], L).
test(setof_order, [true(L == [ali,kim,lee,park,smith]), nondet]) :-
    sort_by_distance:sort_by_distance([ali,kim,lee,park,smith], L).
test(empty, [true(L == []), nondet]) :- sort_by_distance:sort_by_distance([], L).

:- end_tests(sort_by_distance).
