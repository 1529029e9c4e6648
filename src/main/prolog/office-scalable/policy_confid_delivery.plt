% plunit tests for policy_confid_delivery.P
:- begin_tests(policy_confid_delivery, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

objs(Os) :-
    retractall(object_facts:object(_,_,_,_,_)),
    forall(member(O, Os), assertz(object_facts:O)).

test(thesis_sample_valid, A == 'Valid') :-
    objs([object(1,'Mail',ali,1,0), object(2,'Fax',kim,0,1), object(3,'Report',park,0,0)]),
    policy_confid_delivery:confid_delivery(A).
test(case1a_receivers, L == [ali,kim,lee]) :-
    objs([object(1,'Mail',kim,1,0), object(2,'Fax',ali,1,0), object(3,'Report',lee,1,1), object(4,'Notes',kim,0,0)]),
    policy_confid_delivery:confid_rcvr_set(L).
test(case1a_invalid_only_answer, As == ['Invalid']) :-
    objs([object(1,'Mail',kim,1,0), object(2,'Fax',ali,1,0), object(3,'Report',lee,1,1), object(4,'Notes',kim,0,0)]),
    findall(A, policy_confid_delivery:confid_delivery(A), As).
test(two_confidential_plus_urgent_and_regular_invalid, As == ['Invalid']) :-
    objs([object(1,'Mail',ali,1,0), object(2,'Fax',kim,1,0), object(3,'CD',lee,0,1), object(4,'Notes',park,0,0)]),
    findall(A, policy_confid_delivery:confid_delivery(A), As).
test(one_receiver_many_objects_valid, As == ['Valid']) :-
    objs([object(1,'Mail',kim,1,0), object(2,'Notes',kim,1,0)]),
    findall(A, policy_confid_delivery:confid_delivery(A), As).
test(no_confidential, [L, A] == [[], 'Valid']) :-
    objs([object(1,'Mail',kim,0,0)]),
    policy_confid_delivery:confid_rcvr_set(L), policy_confid_delivery:confid_delivery(A).

:- end_tests(policy_confid_delivery).
