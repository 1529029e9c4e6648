% plunit tests for delivery_execution_policy.P (thesis 5.2.1, executing phase)
:- begin_tests(delivery_execution_policy, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

objs(Os) :-
    retractall(object_facts:object(_,_,_,_,_)),
    forall(member(O, Os), assertz(object_facts:O)).

test(present_can_receive, [nondet]) :- delivery_execution_policy:can_receive(ali).
test(absent_cannot_receive, [fail, cleanup(fixture)]) :-
    retract(person_facts:person(kim,N,D,S,R,_)),
    assertz(person_facts:person(kim,N,D,S,R,'Absent')),
    delivery_execution_policy:can_receive(kim).
test(unknown_cannot_receive, [fail]) :- delivery_execution_policy:can_receive(x9).
test(non_atom_person, [error(type_error(atom, 42))]) :-
    delivery_execution_policy:can_receive(42).
test(kinds, Ks == [confidential, confidential, urgent, regular]) :-
    objs([object(1,'Mail',ali,1,0), object(2,'Fax',kim,1,1), object(3,'CD',lee,0,1), object(4,'Notes',park,0,0)]),
    findall(K, (member(I,[1,2,3,4]), delivery_execution_policy:object_kind(I,K)), Ks).
test(confidential_failure, A == abort_and_return) :-
    delivery_execution_policy:failure_action(confidential, 1, A).
test(urgent_first_failure, A == retry_after_remaining) :-
    delivery_execution_policy:failure_action(urgent, 1, A).
test(urgent_second_failure, A == give_up) :-
    delivery_execution_policy:failure_action(urgent, 2, A).
test(regular_failure, A == give_up) :-
    delivery_execution_policy:failure_action(regular, 1, A).
test(bad_kind, [throws(error(_, _))]) :-
    delivery_execution_policy:failure_action(secret, 1, _).
test(start_point, P == secretaryDesk) :-
    delivery_execution_policy:service_start_point(P).


% delivery_visits/1 on the cases of 5.2.4 (person facts of the thesis)
case3([object(1,'Notes',smith,0,0), object(2,'Notes',ali,0,1), object(3,'Mail',kim,0,1),
       object(4,'Fax',lee,1,0), object(5,'Fax',park,0,0), object(6,'Mail',lee,1,0)]).
case2([object(1,'Mail',kim,0,1), object(2,'Notes',ali,0,1), object(3,'Mail',lee,0,1),
       object(4,'Notes',smith,0,1), object(5,'CD',park,0,1)]).
case1b([object(1,'Mail',kim,1,0), object(2,'Notes',kim,1,0)]).

test(visits_case3, Vs == [visit(8408,[lee]), visit(8406,[ali]), visit(8408,[kim]), visit(8410,[park,smith])]) :-
    case3(Os), objs(Os), delivery_execution_policy:delivery_visits(Vs).
test(visits_case2, Vs == [visit(8406,[ali]), visit(8408,[lee,kim]), visit(8410,[park,smith])]) :-
    case2(Os), objs(Os), delivery_execution_policy:delivery_visits(Vs).
test(visits_case1b, Vs == [visit(8408,[kim])]) :-
    case1b(Os), objs(Os), delivery_execution_policy:delivery_visits(Vs).
test(visits_deterministic, N == 1) :-
    case3(Os), objs(Os), aggregate_all(count, delivery_execution_policy:delivery_visits(_), N).
test(visits_none, Vs == []) :-
    objs([]), delivery_execution_policy:delivery_visits(Vs).
% kim (confidential) and lee (regular) share room 8408: two visits
test(confidential_visit_not_joined, Vs == [visit(8408,[kim]), visit(8408,[lee])]) :-
    objs([object(1,'Mail',kim,1,0), object(2,'Fax',lee,0,0)]),
    delivery_execution_policy:delivery_visits(Vs).
% lee, smith urgent (seniority: lee first), kim regular: kim joins lee's
% visit (policy 3: persons in the same location are served at a time).
% Before policy 3 this was [visit(8408,[lee]), visit(8410,[smith]), visit(8408,[kim])].
test(regular_joins_earlier_visit, Vs == [visit(8408,[lee,kim]), visit(8410,[smith])]) :-
    objs([object(1,'Mail',lee,0,1), object(2,'Fax',smith,0,1), object(3,'CD',kim,0,0)]),
    delivery_execution_policy:delivery_visits(Vs).
% the brief's example: the visits are the route of delivery_location/1
test(policy3_three_objects, [Vs, Rooms] == [[visit(8408,[lee,kim]), visit(8410,[park])], [8408,8410]]) :-
    objs([object(1,'Mail',lee,0,1), object(2,'Fax',park,0,1), object(3,'Notes',kim,0,0)]),
    delivery_execution_policy:delivery_visits(Vs),
    plan_obj_delivery:delivery_location(Rooms).
% urgent receivers keep seniority: smith (8410) is not moved into park's
% visit over kim (8408); kim does not join lee's 8408 visit
test(urgent_keeps_seniority, Vs == [visit(8406,[ali]), visit(8408,[lee,kim]), visit(8410,[park,smith])]) :-
    case2(Os), objs(Os), delivery_execution_policy:delivery_visits(Vs).
% a regular receiver does not join a confidential visit of the same room
test(regular_not_into_confidential, Vs == [visit(8408,[lee]), visit(8406,[ali]), visit(8408,[kim])]) :-
    objs([object(1,'Mail',lee,1,0), object(2,'Fax',ali,0,1), object(3,'CD',kim,0,0)]),
    delivery_execution_policy:delivery_visits(Vs).
% an urgent receiver does not join an earlier, non-adjacent visit of its room
test(urgent_not_into_earlier_visit, Vs == [visit(8408,[lee]), visit(8406,[ali]), visit(8408,[kim])]) :-
    objs([object(1,'Mail',lee,1,0), object(2,'Fax',ali,0,1), object(3,'CD',kim,0,1)]),
    delivery_execution_policy:delivery_visits(Vs).
% the regular park and smith (8410) and the regular ali (8406): by distance
test(regulars_by_room, Vs == [visit(8406,[ali]), visit(8410,[park,smith])]) :-
    objs([object(1,'Mail',smith,0,0), object(2,'Fax',ali,0,0), object(3,'CD',park,0,0)]),
    delivery_execution_policy:delivery_visits(Vs).

notes(Ls) :- delivery_execution_policy:visit_notes(Ls).

test(notes_case3, Ls == ["Room 8408 is visited twice: the confidential hand-over to lee is made alone (one person at a time), and kim's urgent objects follow seniority (ali, Room 8406, first)"]) :-
    case3(Os), objs(Os), notes(Ls).
test(notes_none_case2, Ls == []) :-
    case2(Os), objs(Os), notes(Ls).
test(notes_none_policy3, Ls == []) :-
    objs([object(1,'Mail',lee,0,1), object(2,'Fax',park,0,1), object(3,'Notes',kim,0,0)]), notes(Ls).
test(notes_confidential_then_same_room, Ls == ["Room 8408 is visited twice: the confidential hand-over to kim is made alone (one person at a time)"]) :-
    objs([object(1,'Mail',kim,1,0), object(2,'Fax',lee,0,0)]), notes(Ls).
test(notes_regular_after_confidential, Ls == ["Room 8408 is visited twice: the confidential hand-over to lee is made alone (one person at a time), and kim is served in the plan's order (after ali, Room 8406)"]) :-
    objs([object(1,'Mail',lee,1,0), object(2,'Fax',ali,0,1), object(3,'CD',kim,0,0)]), notes(Ls).
test(notes_invalid, Ls == []) :-
    objs([object(1,'Mail',kim,1,0), object(2,'Fax',ali,1,0)]), notes(Ls).
test(notes_nothing, Ls == []) :-
    objs([]), notes(Ls).
test(notes_det, N == 1) :-
    case3(Os), objs(Os), aggregate_all(count, notes(_), N).
test(visits_unknown_receiver_left_out, Vs == [visit(8408,[kim]), visit(8410,[park])]) :-
    objs([object(1,'Mail',kim,0,1), object(2,'Fax',x9,0,0), object(3,'CD',park,0,0)]),
    delivery_execution_policy:delivery_visits(Vs).

test(objects_for_lee, Ids == [4,6]) :-
    case3(Os), objs(Os), delivery_execution_policy:objects_for(lee, Ids).
test(objects_for_ascending, Ids == [2,5,9]) :-
    objs([object(9,'Mail',kim,0,0), object(2,'Fax',kim,0,1), object(3,'CD',lee,0,0), object(5,'CD',kim,1,0)]),
    delivery_execution_policy:objects_for(kim, Ids).
test(objects_for_nobody, Ids == []) :-
    case3(Os), objs(Os), delivery_execution_policy:objects_for(x9, Ids).

test(secretary_may_request) :- delivery_execution_policy:may_request(secretary).
test(staff_may_not_request, [fail]) :- delivery_execution_policy:may_request(kim).
test(secretary_may_cancel) :- delivery_execution_policy:may_cancel(secretary, 3).
test(receiver_may_not_cancel, [fail]) :- delivery_execution_policy:may_cancel(kim, 3).

test(refusal_none, [fail]) :-
    objs([object(1,'Mail',ali,0,1), object(2,'Fax',kim,0,0)]),
    delivery_execution_policy:plan_refusal(_).
test(refusal_order, Rs == [too_many_confidential([ali,kim]), unknown_receivers([3-bob]), nothing_to_deliver]) :-
    objs([object(1,'Mail',ali,1,0), object(2,'Fax',kim,1,0), object(3,'CD',bob,0,0)]),
    delivery_execution_policy:plan_refusal(R1),
    objs([object(3,'CD',bob,0,0)]),
    delivery_execution_policy:plan_refusal(R2),
    objs([]),
    delivery_execution_policy:plan_refusal(R3),
    Rs = [R1, R2, R3].
test(refusal_unlisted_room, [R == unlisted_rooms([8410-park, 8410-smith]), cleanup(fixture)]) :-
    retract(room_facts:room(8410)),
    objs([object(1,'Mail',ali,0,0), object(2,'CD',park,0,0), object(3,'CD',smith,0,1)]),
    delivery_execution_policy:plan_refusal(R).
test(refusal_text_unlisted_room, T == "The rooms of the delivery service (room/1) do not list 8410 (the room of park, smith); add the room to the rooms file or correct the person database.") :-
    delivery_execution_policy:refusal_text(unlisted_rooms([8410-park, 8410-smith]), T).
test(refusal_text_confidential, T == "Too many confidential receivers: [ali,kim]. Please select only one receiver for your request.") :-
    delivery_execution_policy:refusal_text(too_many_confidential([ali,kim]), T).
test(refusal_text_unknown, [T == "Unknown receiver(s): bob (object 1). The person database knows: ali, kim", cleanup(fixture)]) :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    assertz(person_facts:person(ali,'A. Ali','Director',200404,8406,'Present')),
    assertz(person_facts:person(kim,'B. Kim','Sr. Res. Scientist',200509,8408,'Present')),
    delivery_execution_policy:refusal_text(unknown_receivers([1-bob]), T).

test(refusal_lists_at_most_20, T == "a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15, a16, a17, a18, a19, a20 and 5 more") :-
    numlist(1, 25, Ns), findall(A, ( member(N, Ns), atom_concat(a, N, A) ), As),
    delivery_execution_policy:listed(As, T0), atom_string(T0, T).
test(refusal_lists_few_whole, T == 'x, y') :-
    delivery_execution_policy:listed([x, y], T).

test(retry_limit, N == 10) :-
    delivery_execution_policy:retry_limit(N).

:- end_tests(delivery_execution_policy).
