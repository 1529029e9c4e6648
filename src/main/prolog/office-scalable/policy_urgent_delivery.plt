% plunit tests for policy_urgent_delivery.P
:- begin_tests(policy_urgent_delivery, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

objs(Os) :-
    retractall(object_facts:object(_,_,_,_,_)),
    forall(member(O, Os), assertz(object_facts:O)).

test(case2, L == [ali,lee,kim,park,smith]) :-
    objs([object(1,'Mail',kim,0,1), object(2,'Notes',ali,0,1), object(3,'Mail',lee,0,1), object(4,'Notes',smith,0,1), object(5,'CD',park,0,1)]),
    policy_urgent_delivery:urgent_delivery_list(L).
test(none_urgent, Ls == [[]]) :-
    objs([object(1,'Mail',kim,0,0)]),
    findall(L, policy_urgent_delivery:urgent_delivery_list(L), Ls).

:- end_tests(policy_urgent_delivery).
