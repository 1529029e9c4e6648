% plunit tests for handover_policy.P (hospital)
:- begin_tests(handover_policy).

hp(G) :- call(handover_policy:G).

test(wait_medicine_inherits, Ws == [60, 120]) :-
    findall(W, ( member(K, [take, hand]), hp(handover_wait(deliverMedicine, K, W)) ), Ws).
test(wait_meet, W == 180) :-
    hp(handover_wait(guidePatient, meet, W)).
test(no_wait_guide, [fail]) :-
    hp(handover_wait(guidePatient, guide, _)).
test(no_wait_info, [fail]) :-
    hp(handover_wait(provideInfo, inform, _)).
test(wait_det, N == 1) :-
    aggregate_all(count, hp(handover_wait(deliverObject, hand, _)), N).
test(wait_kind_unbound, [error(instantiation_error)]) :-
    hp(handover_wait(deliverObject, _, _)).
test(failure_give_up, A == give_up) :-
    hp(handover_failure_action(deliverMedicine, hand, A)).
test(failure_default, A == give_up) :-
    hp(handover_failure_action(provideInfo, inform, A)).
test(safe_place, P == nursesRoom) :-
    hp(safe_place(p03, P)).
test(medicine_taken_goes_back,
     S == [step(nursesRoom, "bring the medicine back to nursesRoom, where it was taken",
                "the medicine is back in nursesRoom")]) :-
    hp(cancellation_procedure(deliverMedicine, n01, p02, nursesRoom, femaleWard, [take], S)).
test(object_taken_goes_back, [true(P == drugStore)]) :-
    hp(cancellation_procedure(deliverObject, d01, n01, drugStore, doctorsRoom, [take], [step(P, _, _)])).
test(nothing_taken_yet, S == []) :-
    hp(cancellation_procedure(deliverMedicine, n01, p02, nursesRoom, femaleWard, [], S)).
test(already_handed, S == []) :-
    hp(cancellation_procedure(deliverMedicine, n01, p02, nursesRoom, femaleWard, [take, hand], S)).
test(patient_met_to_safety,
     S == [step(nursesRoom, "take p03 to nursesRoom, where a nurse looks after them",
                "p03 is left in the care of the nurses in nursesRoom")]) :-
    hp(cancellation_procedure(guidePatient, d01, p03, doctorsRoom, vipCabin, [meet], S)).
test(patient_not_met, S == []) :-
    hp(cancellation_procedure(guidePatient, d01, p03, doctorsRoom, vipCabin, [], S)).
test(info_nothing_carried, S == []) :-
    hp(cancellation_procedure(provideInfo, p02, p03, femaleWard, maleWard, [notes], S)).
test(procedure_done_not_list, [error(type_error(list(atom), take))]) :-
    hp(cancellation_procedure(deliverMedicine, n01, p02, nursesRoom, femaleWard, take, _)).

:- end_tests(handover_policy).
