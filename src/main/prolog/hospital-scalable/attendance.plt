% plunit tests for attendance.P
:- begin_tests(attendance, [cleanup(retractall(attendance:absent(_)))]).

test(nurse_hands_over_the_medicine, P == n01) :-
    attendance:met_at_task(deliverMedicine, 1, n01, p02, P).
test(patient_takes_the_medicine, P == p02) :-
    attendance:met_at_task(deliverMedicine, 2, n01, p02, P).
test(guided_patient_is_met_at_the_start, P == p03) :-
    attendance:met_at_task(guidePatient, 1, d01, p03, P).
test(guided_patient_came_along, fail) :-
    attendance:met_at_task(guidePatient, 2, d01, p03, _).
test(nobody_absent_nobody_missing, fail) :-
    retractall(attendance:absent(_)),
    attendance:missing_at_task(provideInfo, 1, p02, p03, _).
test(absent_patient_is_missing, P == p03) :-
    retractall(attendance:absent(_)),
    assertz(attendance:absent(p03)),
    attendance:missing_at_task(guidePatient, 1, d01, p03, P).
test(absent_patient_is_not_needed_by_the_nurse_pick_up, fail) :-
    retractall(attendance:absent(_)),
    assertz(attendance:absent(p02)),
    attendance:missing_at_task(deliverMedicine, 1, n01, p02, _).

:- end_tests(attendance).
