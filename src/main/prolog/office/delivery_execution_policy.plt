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

:- end_tests(delivery_execution_policy).
