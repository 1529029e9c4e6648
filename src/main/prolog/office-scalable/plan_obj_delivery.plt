% plunit tests for plan_obj_delivery.P: the thesis's cases of 5.2.4
:- begin_tests(plan_obj_delivery, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

objs(Os) :-
    retractall(object_facts:object(_,_,_,_,_)),
    forall(member(O, Os), assertz(object_facts:O)).

case(c1a, [object(1,'Mail',kim,1,0), object(2,'Fax',ali,1,0), object(3,'Report',lee,1,1), object(4,'Notes',kim,0,0)]).
case(c1b, [object(1,'Mail',kim,1,0), object(2,'Notes',kim,1,0)]).
case(c2,  [object(1,'Mail',kim,0,1), object(2,'Notes',ali,0,1), object(3,'Mail',lee,0,1), object(4,'Notes',smith,0,1), object(5,'CD',park,0,1)]).
% the thesis prints object(6.'Mail'.lee.1.0) (OCR); read as object(6,'Mail',lee,1,0)
case(c3,  [object(1,'Notes',smith,0,0), object(2,'Notes',ali,0,1), object(3,'Mail',kim,0,1), object(4,'Fax',lee,1,0), object(5,'Fax',park,0,0), object(6,'Mail',lee,1,0)]).
case(two_confid_mixed, [object(1,'Mail',ali,1,0), object(2,'Fax',kim,1,0), object(3,'CD',lee,0,1), object(4,'Notes',park,0,0), object(5,'Notes',smith,0,0)]).
case(unknown, [object(1,'Mail',kim,0,1), object(2,'Fax',x9,0,0), object(3,'CD',park,0,0)]).

use(C) :- case(C, Os), objs(Os).

plan(P, L) :- plan_obj_delivery:delivery_list(P), plan_obj_delivery:delivery_location(L).

test(case1a_invalid, [A, R] == ['Invalid', [ali,kim,lee]]) :-
    use(c1a), plan_obj_delivery:confid_delivery(A), plan_obj_delivery:confid_rcvr_set(R).
test(case1a_message, Out == "Error in your delivery request !\nToo many confidential receivers:[ali,kim,lee]\nPlease select only one receiver for your requst.\n") :-
    use(c1a), with_output_to(string(Out), plan_obj_delivery:plan_obj_delivery).
test(case1b, [A, P, L] == ['Valid', [kim], [8408]]) :-
    use(c1b), plan_obj_delivery:confid_delivery(A), plan(P, L).
test(case2, [P, L] == [[ali,lee,kim,park,smith], [8406,8408,8410]]) :-
    use(c2), plan(P, L).
% policy text: the confidential receiver (lee) comes first; the thesis
% printed [ali,lee,kim,park,smith] / [8406,8408,8410] (see PORTING.md)
test(case3_confidential_first, [P, L] == [[lee,ali,kim,park,smith], [8408,8406,8410]]) :-
    use(c3), plan(P, L).
test(case3_deterministic, N == 1) :-
    use(c3), aggregate_all(count, plan(_, _), N).
test(two_confidential_plus_urgent_and_regular, A == 'Invalid') :-
    use(two_confid_mixed), plan_obj_delivery:confid_delivery(A).
test(confid_delivery_list_empty_when_invalid, L == []) :-
    use(two_confid_mixed), plan_obj_delivery:confid_delivery_list(L).
test(urgent_list_added_case3, L == [lee,ali,kim]) :-
    use(c3), plan_obj_delivery:urgent_list_added(L).
test(unknown_receiver, Us == [2-x9]) :-
    use(unknown), findall(O-R, plan_obj_delivery:unknown_receiver(O, R), Us).
test(unknown_receiver_left_out, [P, L] == [[kim,park], [8408,8410]]) :-
    use(unknown), plan(P, L).
test(valid_plan_message, Out == "Your delivery request is valid.\nI am going to process your request with this plan-\nPersons: [kim]\nLocations: [8408]\n") :-
    use(c1b), with_output_to(string(Out), plan_obj_delivery:plan_obj_delivery).

test(unranked_receiver, [Us == [joe-'Janitor'], cleanup(fixture)]) :-
    assertz(person_facts:person(joe,'J. Doe','Janitor',201001,8410,'Present')),
    objs([object(1,'Mail',kim,0,1), object(2,'Fax',joe,0,1), object(3,'CD',joe,0,1), object(4,'Notes',x9,0,1)]),
    findall(R-D, plan_obj_delivery:unranked_receiver(R, D), Us).
test(unranked_receiver_regular_only, [fail, cleanup(fixture)]) :-
    assertz(person_facts:person(joe,'J. Doe','Janitor',201001,8410,'Present')),
    objs([object(1,'Mail',kim,0,1), object(2,'Fax',joe,0,0)]),
    plan_obj_delivery:unranked_receiver(_, _).
test(no_unranked_receiver_case2, [fail]) :-
    use(c2), plan_obj_delivery:unranked_receiver(_, _).

:- end_tests(plan_obj_delivery).
