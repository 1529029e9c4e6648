% plunit tests of the care home's policies: the order (who is out, care
% level, arrival), the access policy, the catalogue and the door's rules.
:- begin_tests(care_policy).

reqs(Rs) :-
    retractall(service_request_facts:service_request(_,_,_,_,_,_)),
    forall(member(R, Rs), assertz(service_request_facts:R)).
out(Us) :-
    retractall(attendance:absent(_)),
    forall(member(U, Us), assertz(attendance:absent(U))).

morning :-
    out([]),
    reqs([service_request(1, deliverMeal, c02, r03, kitchen, room3),
          service_request(2, deliverMedicine, n01, r04, nursesStation, room4),
          service_request(3, escortResident, c01, r02, room2, garden),
          service_request(4, deliverMeal, c02, r01, kitchen, room1)]).

% Care level before arrival order: r04 and r01 (level 3) first, in the
% order they asked; then r02 (level 2); then r03 (level 1), who asked first.
test(care_level_before_arrival, Ids == [2, 4, 3, 1]) :-
    morning, sorted_service_request:sorted_service_request(Ids).
% Whoever asks: the nurse's request for a level-1 resident waits behind
% a carer's for a level-3 one.
test(same_care_first_come_first_served, Ids == [1, 2]) :-
    out([]),
    reqs([service_request(1, deliverMeal, c02, r01, kitchen, room1),
          service_request(2, deliverMeal, c02, r04, kitchen, room4)]),
    sorted_service_request:sorted_service_request(Ids).
test(nurse_waits_behind_care_level, Ids == [2, 1]) :-
    out([]),
    reqs([service_request(1, deliverMedicine, n01, r03, nursesStation, room3),
          service_request(2, deliverMeal, c02, r01, kitchen, room1)]),
    sorted_service_request:sorted_service_request(Ids).
% A resident who is out is visited later, whatever their care level.
test(out_is_visited_later, Ids == [4, 3, 1, 2]) :-
    morning, out([r04]), sorted_service_request:sorted_service_request(Ids).
test(plan_locations, Locs == [202, 206, 201, 203, 204, 211, 201, 205]) :-
    morning, out([]), service_plan:service_plan(Locs).
test(explain_out, true) :-
    morning, out([r04]), explain_plan:explain_plan(Lines),
    member(L, Lines), sub_string(L, _, _, _, "K. Sato (Care Level 3) is out, so the robot visits them later"), !.
test(explain_first, L == "request 2 (deliverMedicine by n01 for r04, nursesStation->room4) first: K. Sato (Care Level 3) needs the most care of the residents waiting (care level policy)") :-
    morning, explain_plan:explain_plan([L|_]).

% access: residents for themselves; only staff drive the robot
test(resident_own_meal, D-R == allow-category_may_request) :-
    access_policy:access(r01, request(deliverMeal, r01), D, R).
test(resident_not_for_neighbour, D-R == deny-residents_ask_for_themselves) :-
    access_policy:access(r01, request(deliverMeal, r02), D, R).
test(resident_no_medicine, D-R == deny-category_may_request) :-
    access_policy:access(r01, request(deliverMedicine, r01), D, R).
test(carer_no_medicine, D-R == deny-category_may_request) :-
    access_policy:access(c01, request(deliverMedicine, r01), D, R).
test(nurse_medicine, D == allow) :-
    access_policy:access(n01, request(deliverMedicine, r01), D, _).
test(resident_may_brake, D == allow) :-
    access_policy:access(r03, brake, D, _).
test(resident_no_start, T == "only the staff (nurses, carers, the manager, the operator) may start the robot") :-
    access_policy:access(r03, start, deny, R), access_policy:refusal_text(R, start, T).
test(operator_starts, D == allow) :-
    access_policy:access(operator, start, D, _).

% the catalogue
test(escort_runs_as_guidance, C == [escortResident, guidePatient]) :-
    task_procedure_base:service_chain(escortResident, C).
test(meal_tasks, Ts == [task(kitchen, "collect the meal at kitchen"), task(room3, "hand the meal to r03")]) :-
    task_procedure_base:service_tasks(deliverMeal, c02, r03, kitchen, room3, Ts).
test(meal_hand_over_kinds, Ks == [take, hand]) :-
    findall(K, ( member(N, [1, 2]), task_procedure_base:service_task_kind(deliverMeal, N, K) ), Ks).
test(escort_broken_off_goes_to_the_lounge, S == [step(lounge, "take r02 to lounge, where a carer looks after them", "r02 is left in the care of the carers in lounge")]) :-
    handover_policy:cancellation_procedure(escortResident, c01, r02, room2, garden, [meet], S).
test(meal_for_a_carer_refused, true) :-
    out([]),
    reqs([service_request(1, deliverMeal, c02, c01, kitchen, room3)]),
    sorted_service_request:invalid_request(1, not_for(deliverMeal, c01)), !.

% the door's duplicate rule
test(duplicate, E == 1) :-
    reqs([service_request(1, deliverMeal, c02, r03, kitchen, room3),
          service_request(2, deliverMeal, c02, r03, kitchen, room3)]),
    service_execution_policy:duplicate_request(2, E).

% preemption: only medicine, for who needs more care, never into an escort
test(medicine_preempts_a_meal) :-
    reqs([service_request(1, deliverMeal, c02, r03, kitchen, room3),
          service_request(2, deliverMedicine, n01, r01, nursesStation, room1)]),
    service_execution_policy:preempts(2, 1).
test(meal_does_not_preempt, fail) :-
    reqs([service_request(1, deliverMeal, c02, r03, kitchen, room3),
          service_request(2, deliverMeal, c02, r01, kitchen, room1)]),
    service_execution_policy:preempts(2, 1).
test(nothing_preempts_an_escort, fail) :-
    reqs([service_request(1, escortResident, c01, r03, room3, garden),
          service_request(2, deliverMedicine, n01, r01, nursesStation, room1)]),
    service_execution_policy:preempts(2, 1).

% attendance: a delivery needs the resident at the hand-over only
test(meal_needs_resident_at_hand, P == r03) :-
    attendance:met_at_task(deliverMeal, 2, c02, r03, P).
test(meal_collected_from_whoever_is_on_duty, fail) :-
    attendance:met_at_task(deliverMeal, 1, c02, r03, _).
test(escort_meets_resident, P == r02) :-
    attendance:met_at_task(escortResident, 1, c01, r02, P).

:- end_tests(care_policy).
