% plunit tests for setting_contract.P (the hospital's answers to the one setting contract): every question
% carries its requests, and the EDB holds none of them before or after.
:- begin_tests(setting_contract).

r(1, request(1, deliverMedicine, n01, p04, nursesRoom, maleWard, none)).
r(2, request(2, guidePatient, d01, p03, femaleWard, vipCabin, none)).
r(3, request(3, provideInfo, p02, p03, maleWard, nursesRoom, none)).
r(4, request(4, guidePatient, p01, p01, receptionRoom, intensiveCareUnit, none)).
r(5, request(5, provideInfo, p04, p04, maleWard, receptionRoom, none)).

no_edb :- \+ service_request_facts:service_request(_, _, _, _, _, _).

test(plan_by_priority_skips_tasks_done, [true(no_edb)]) :-
    retractall(service_request_facts:service_request(_, _, _, _, _, _)),
    r(1, R1), r(2, R2),
    setting_contract:plan([R1, R2], [done(2, 1)], plan(Order, Visits, _)),
    Order == [2, 1],
    Visits = [visit(place_id(_), [task(2, 1)]), visit(place_id(_), [task(1, 0)]), visit(place_id(_), [task(1, 1)])].

test(summary_names_the_requester, [true(sub_string(S, 0, _, _, "request 2 (doctor A. Matin: guidePatient femaleWard -> vipCabin)"))]) :-
    r(1, R1), r(2, R2),
    setting_contract:plan([R1, R2], [], plan(_, _, S)).

test(nothing_to_plan, P == plan([], [], "nothing to do")) :-
    setting_contract:plan([], [], P).

test(a_patient_asks_information_for_another_patient, A = accepted(_)) :-
    r(1, R1),
    setting_contract:intake(form(3, provideInfo, p02, p03, maleWard, nursesRoom, none), [R1], A).

test(an_exact_duplicate_is_refused, [true(sub_string(T, _, _, _, "request 1, still outstanding"))]) :-
    r(1, R1),
    setting_contract:intake(form(4, deliverMedicine, n01, p04, nursesRoom, maleWard, none), [R1], refused(T, none)).

test(a_form_without_to_is_malformed, A == malformed("the request has no 'to'")) :-
    setting_contract:intake(form(5, provideInfo, p02, p03, maleWard, none, none), [], A).

test(hand_overs_from_the_policy, T == tasks([task(nursesRoom, "take the medicine from n01", take, n01),
                                            task(maleWard, "hand the medicine to p04", hand, p04)])) :-
    r(1, R1), setting_contract:request_tasks(R1, T).

test(explanation_names_each_request, [true(Ids == [[2], [1]])]) :-
    r(1, R1), r(2, R2),
    setting_contract:explanation([R1, R2], Steps),
    findall(I, member(step(I, _), Steps), Ids).

test(may_cancel_own_and_staff, [true((P == [3], N == [1, 2, 3]))]) :-
    r(1, R1), r(2, R2), r(3, R3),
    setting_contract:may_cancel(p02, [R1, R2, R3], P),
    setting_contract:may_cancel(n01, [R1, R2, R3], N).

test(arrival_done, A == result(done, done, none, event(task, "At maleWard: hand the medicine to p04"), none)) :-
    r(1, R1),
    setting_contract:arrival(R1, 2, 1, maleWard, "hand the medicine to p04", true, arrived, [], A).

test(unconfirmed_hand_over_gives_up, [true(M == give_up)]) :-
    r(1, R1),
    setting_contract:arrival(R1, 2, 1, maleWard, "hand the medicine to p04", true, unconfirmed, [], result(M, _, _, _, _)).

test(medicine_taken_goes_back, [true(Steps = [step(nursesRoom, _, _)])]) :-
    r(1, R1), setting_contract:cancellation(R1, 1, Steps).

test(nothing_on_board_nothing_to_do, Steps == []) :-
    r(1, R1), setting_contract:cancellation(R1, 0, Steps).


% plan_entries/2 against plan/3: the entries in the order of their keys, their visits in turn (those of tasks
% done left out), the parts joined, are plan/3's answer, for every order the requests come in.
entries_plan(Requests, Done, plan(Order, Visits, Summary)) :-
    setting_contract:plan_entries(Requests, entries(Es)),
    findall(K-E, ( member(E, Es), E = entry(_, K, _, _) ), Keyed),
    keysort(Keyed, Sorted),
    findall(Id, member(_-entry(Id, _, _, _), Sorted), Order),
    findall(V, ( member(_-entry(Id, _, Vs, _), Sorted),
                 ( member(done(Id, N), Done) -> true ; N = 0 ),
                 length(Skip, N), append(Skip, Left, Vs), member(V, Left) ), Visits),
    findall(P, member(_-entry(_, _, _, P), Sorted), Parts),
    ( Parts == [] -> Summary = "nothing to do" ; atomic_list_concat(Parts, ', ', Summary) ).

test(entries_give_plan_3s_answer_in_every_arrival_order, [true(no_edb), forall(permutation([1, 2, 3, 4, 5], Ids))]) :-
    findall(R, ( member(I, Ids), r(I, R) ), Rs),
    setting_contract:plan(Rs, [done(3, 1)], Full),
    entries_plan(Rs, [done(3, 1)], Kept),
    Kept == Full.

test(a_request_without_a_key_is_a_problem, A = problem(_)) :-
    setting_contract:plan_entries([request(9, deliverMedicine, nobody, p04, nursesRoom, maleWard, none)], A).

:- end_tests(setting_contract).

:- begin_tests(setting_contract_legs).

test(the_thesis_drives_a_leg_to_its_end, [fail]) :-
    setting_contract:preempts_leg(request(3, guidePatient, d01, p03, doctorsRoom, vipCabin, none),
                                  request(2, deliverMedicine, n01, p02, nursesRoom, femaleWard, none),
                                  [request(2, deliverMedicine, n01, p02, nursesRoom, femaleWard, none),
                                   request(3, guidePatient, d01, p03, doctorsRoom, vipCabin, none)]).

:- end_tests(setting_contract_legs).
