% plunit tests for the fetchLinen example (task_procedure_base.P of this
% folder; the other modules are copies of hospital/)
:- begin_tests(fetch_linen).

tpb(G) :- call(task_procedure_base:G).

reqs(Rs) :-
    retractall(service_request_facts:service_request(_,_,_,_,_,_)),
    forall(member(R, Rs), assertz(service_request_facts:R)).

linen_requests([service_request(1, fetchLinen, n01, n01, supportRoom, femaleWard),
                service_request(2, deliverMedicine, n01, p02, nursesRoom, femaleWard)]).

test(services, Ss == [guidePatient, deliverMedicine, provideInfo, deliverObject, fetchLinen]) :-
    findall(S, tpb(service(S)), Ss).
test(chain, C == [fetchLinen, deliverObject]) :- tpb(service_chain(fetchLinen, C)).
test(words, W == "fetch linen") :- tpb(service_words(fetchLinen, W)).
test(console_word, S == fetchLinen) :- tpb(console_word(linen, S)).
test(carries, O == linen) :- tpb(carries(fetchLinen, O)).
test(may_be_for, Cs == [nurse, patient]) :- findall(C, tpb(may_be_for(fetchLinen, C)), Cs).
% the task procedure is deliverObject's, inherited along is_a/2
test(tasks, T == [task(supportRoom, "take the linen from n01"), task(femaleWard, "hand the linen to n01")]) :-
    tpb(service_tasks(fetchLinen, n01, n01, supportRoom, femaleWard, T)).
test(support_room_id, Id == 103) :- once(location_name2id:location_id(supportRoom, Id)).
test(staff_may_request) :-
    service_execution_policy:may_request(n01, fetchLinen),
    service_execution_policy:may_request(d01, fetchLinen).
test(patient_may_not_request, [fail]) :-
    service_execution_policy:may_request(p04, fetchLinen).
test(plan, [L, Ls, Bad] == [[1,2], [103,109,101,109], []]) :-
    linen_requests(Rs), reqs(Rs),
    sorted_service_request:sorted_service_request(L),
    service_plan:service_plan(Ls),
    findall(I-W, sorted_service_request:invalid_request(I, W), Bad).
test(refused, Bad == [3-not_allowed(p04, fetchLinen), 4-not_for(fetchLinen, d01)]) :-
    linen_requests(Rs0),
    append(Rs0, [service_request(3, fetchLinen, p04, p04, supportRoom, maleWard),
                 service_request(4, fetchLinen, n01, d01, supportRoom, doctorsRoom)], Rs),
    reqs(Rs),
    findall(I-W, sorted_service_request:invalid_request(I, W), Bad).
test(text_not_for, T == "fetchLinen cannot be done for d01: d01 is a doctor, and fetchLinen is for a nurse or a patient") :-
    sorted_service_request:reason_text(not_for(fetchLinen, d01), T).

:- end_tests(fetch_linen).
