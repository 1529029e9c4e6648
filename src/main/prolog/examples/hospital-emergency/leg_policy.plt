% plunit tests for examples/hospital-emergency/leg_policy.P
:- begin_tests(leg_policy).

requests :-
    retractall(service_request_facts:service_request(_, _, _, _, _, _)),
    assertz(service_request_facts:service_request(2, deliverMedicine, n01, p02, nursesRoom, femaleWard)),
    assertz(service_request_facts:service_request(3, guidePatient, d01, p03, doctorsRoom, vipCabin)).

test(a_doctor_interrupts, [setup(requests)]) :- leg_policy:interrupts_leg(3, 2).
test(a_nurse_does_not, [setup(requests), fail]) :- leg_policy:interrupts_leg(2, 3).

test(the_contract_turns_the_robot_for_the_doctor) :-
    setting_contract:preempts_leg(request(3, guidePatient, d01, p03, doctorsRoom, vipCabin, none),
                                  request(2, deliverMedicine, n01, p02, nursesRoom, femaleWard, none),
                                  [request(2, deliverMedicine, n01, p02, nursesRoom, femaleWard, none),
                                   request(3, guidePatient, d01, p03, doctorsRoom, vipCabin, none)]).

:- end_tests(leg_policy).
