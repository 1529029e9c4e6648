% plunit tests for policy_regular_delivery.P
:- begin_tests(policy_regular_delivery, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

objs(Os) :-
    retractall(object_facts:object(_,_,_,_,_)),
    forall(member(O, Os), assertz(object_facts:O)).

test(case3_regular_includes_non_urgent_confidential, L == [lee,park,smith]) :-
    objs([object(1,'Notes',smith,0,0), object(2,'Notes',ali,0,1), object(3,'Mail',kim,0,1), object(4,'Fax',lee,1,0), object(5,'Fax',park,0,0), object(6,'Mail',lee,1,0)]),
    policy_regular_delivery:regular_delivery_list(L).
test(none_regular, Ls == [[]]) :-
    objs([object(1,'Mail',kim,0,1)]),
    findall(L, policy_regular_delivery:regular_delivery_list(L), Ls).

:- end_tests(policy_regular_delivery).
