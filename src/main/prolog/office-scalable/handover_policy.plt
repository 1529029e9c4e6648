% plunit tests for handover_policy.P (office)
:- begin_tests(handover_policy).

test(hand_waits, W == 90) :-
    handover_policy:handover_wait(deliverObject, hand, W).
test(take_does_not_wait, [fail]) :-
    handover_policy:handover_wait(deliverObject, take, _).
test(unknown_service_does_not_wait, [fail]) :-
    handover_policy:handover_wait(fetchCoffee, hand, _).
test(kind_unbound, [error(instantiation_error)]) :-
    handover_policy:handover_wait(deliverObject, _, _).

:- end_tests(handover_policy).
