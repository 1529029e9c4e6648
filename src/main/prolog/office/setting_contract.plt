% plunit tests for setting_contract.P (the office's answers to the one setting contract): objects travel with
% each question; the desk completes a form; the failure action of the object's kind follows an absence.
:- begin_tests(setting_contract).

r(1, request(1, deliverObject, secretary, lee, secretaryDesk, 8408, item('Fax', true, false))).
r(2, request(2, deliverObject, secretary, ali, secretaryDesk, 8406, item('Mail', false, false))).

no_edb :- \+ object_facts:object(_, _, _, _, _).

test(the_desk_completes_the_form, A == accepted(request(7, deliverObject, secretary, kim, secretaryDesk, 8408, item('Mail', false, true)))) :-
    setting_contract:intake(form(7, deliverObject, secretary, kim, none, none, item(mail, false, true)), [], A).

test(a_mistyped_category_is_refused_with_the_known_ones, [true(memberchk('Mail', Known))]) :-
    setting_contract:intake(form(8, deliverObject, secretary, kim, none, none, item('Mial', false, false)), [],
                            refused(_, guess('Mial', Known))).

test(only_the_secretary_requests, [true(sub_string(T, 0, _, _, "kim may not request deliveries"))]) :-
    setting_contract:intake(form(9, deliverObject, kim, lee, none, none, item('Mail', false, false)), [], refused(T, none)).

test(an_office_form_has_no_places, A = malformed(_)) :-
    setting_contract:intake(form(10, deliverObject, secretary, lee, secretaryDesk, 8408, item('Mail', false, false)), [], A).

test(confidential_first, [true((Order == [1, 2], no_edb))]) :-
    retractall(object_facts:object(_, _, _, _, _)),
    r(1, R1), r(2, R2),
    setting_contract:plan([R2, R1], [], plan(Order, [visit(place_id(8408), [task(1, 1)]), visit(place_id(8406), [task(2, 1)])], _)).

test(explanation_by_receiver, [true(Ids == [[1], [2]])]) :-
    r(1, R1), r(2, R2),
    setting_contract:explanation([R1, R2], Steps),
    findall(I, member(step(I, _), Steps), Ids).

test(delivered, A == result(done, done, none, event(delivered, "Delivered object 1 (Fax, confidential) to lee"), none)) :-
    r(1, R1), r(2, R2),
    setting_contract:arrival(R1, 2, 1, '8408', "hand it", true, arrived, [R1, R2], A).

test(an_unreachable_room_follows_the_failure_action, [true((M == abort_round, sub_string(T, _, _, _, "could not reach Room 8408")))]) :-
    r(1, R1),
    setting_contract:arrival(R1, 2, 1, '8408', "hand it", true, failed("blocked"), [R1], result(M, _, _, event(not_delivered, T), _)).

test(label_is_the_kind, K == confidential) :-
    r(1, R1), setting_contract:request_label(R1, K).

test(an_object_taken_rides_back_with_the_round, A == with_the_round) :-
    r(1, R1), setting_contract:cancellation(R1, 1, A).

test(nothing_taken_nothing_to_do, A == []) :-
    r(1, R1), setting_contract:cancellation(R1, 0, A).

test(retry_limit_from_the_policy, N == 10) :-
    setting_contract:retry_limit(N).

:- end_tests(setting_contract).
