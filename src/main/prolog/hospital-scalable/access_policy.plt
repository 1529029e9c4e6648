% plunit tests for access_policy.P (hospital)
:- begin_tests(access_policy).

ap(G) :- call(access_policy:G).

test(roles, Rs == [manager-manager, operator-operator, d01-doctor, n01-nurse, p01-patient]) :-
    findall(U-R, ( ap(role(U, R)), memberchk(U, [manager, operator, d01, n01, p01]) ), Rs).
test(patient_no_medicine, D-R == deny-category_may_request) :-
    ap(access(p02, request(deliverMedicine, p02), D, R)).
test(patient_info_for_self, D-R == allow-category_may_request) :-
    ap(access(p02, request(provideInfo, p02), D, R)).
test(patient_info_for_another, D-R == allow-patients_may_ask_information_for_others) :-
    ap(access(p02, request(provideInfo, p03), D, R)).
test(patient_not_guided_for_another, D-R == deny-patients_ask_for_themselves) :-
    ap(access(p02, request(guidePatient, p03), D, R)).
test(operator_starts, D-R == allow-staff_drive_the_robot) :-
    ap(access(operator, start, D, R)).
test(operator_orders_nothing, D-R == deny-operator_orders_nothing) :-
    ap(access(operator, request(provideInfo, p02), D, R)).
test(nurse_medicine, D-R == allow-category_may_request) :-
    ap(access(n01, request(deliverMedicine, p02), D, R)).
test(manager_orders_nothing, D-R == deny-manager_orders_nothing) :-
    ap(access(manager, request(provideInfo, p02), D, R)).
test(unknown_user, D-R == deny-unknown_user) :-
    ap(access(nobody, brake, D, R)).
test(patient_brakes, D-R == allow-anyone_may_brake) :-
    ap(access(p01, brake, D, R)).
test(patient_no_release, D-R == deny-no_rule_allows) :-
    ap(access(p01, release, D, R)).
test(nurse_starts, D-R == allow-staff_drive_the_robot) :-
    ap(access(n01, start, D, R)).
test(patient_sees_own, D == allow) :-
    ap(access(p02, see(n01, p02), D, _)).
test(patient_not_others, D == deny) :-
    ap(access(p02, see(n01, p03), D, _)).
test(patient_no_plan_event, D == deny) :-
    ap(access(p02, see_event(plan), D, _)).
test(patient_brake_event, D-R == allow-robot_events_are_public) :-
    ap(access(p02, see_event(braked), D, R)).
test(manager_users, D == allow) :-
    ap(access(manager, manage_users, D, _)).
test(nurse_no_users, D == deny) :-
    ap(access(n01, manage_users, D, _)).
test(access_det, N == 1) :-
    aggregate_all(count, ap(access(n01, start, _, _)), N).
test(text_medicine, T == "only a doctor or nurse may request deliverMedicine") :-
    ap(refusal_text(category_may_request, request(deliverMedicine, p02), T)).
test(text_release, T == "only the ward's staff (doctors, nurses, the manager, the operator) may release the robot") :-
    ap(refusal_text(no_rule_allows, release, T)).

:- end_tests(access_policy).
