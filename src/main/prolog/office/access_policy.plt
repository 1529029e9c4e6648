% plunit tests for access_policy.P (office)
:- begin_tests(access_policy).

ap(G) :- call(access_policy:G).

test(roles, Rs == [manager, secretary, staff]) :-
    findall(R, ( member(U, [manager, secretary, kim]), ap(role(U, R)) ), Rs).
test(operator_drives, D-R == allow-desk_drives_the_robot) :-
    ap(access(operator, start, D, R)).
test(operator_orders_nothing, D-R == deny-requester_may_request) :-
    ap(access(operator, request(deliverObject, kim), D, R)).
test(secretary_requests, D-R == allow-requester_may_request) :-
    ap(access(secretary, request(deliverObject, kim), D, R)).
test(staff_may_not_request, D-R == deny-requester_may_request) :-
    ap(access(kim, request(deliverObject, lee), D, R)).
test(receiver_sees_category, D == allow) :-
    ap(access(kim, see_category(secretary, kim), D, _)).
test(manager_no_category, D-R == deny-no_rule_allows) :-
    ap(access(manager, see_category(secretary, kim), D, R)).
test(other_staff_no_category, D == deny) :-
    ap(access(lee, see_category(secretary, kim), D, _)).
test(staff_sees_own, D == allow) :-
    ap(access(kim, see(secretary, kim), D, _)).
test(staff_not_others, D == deny) :-
    ap(access(kim, see(secretary, lee), D, _)).
test(manager_sees_requests, D == allow) :-
    ap(access(manager, see(secretary, lee), D, _)).
test(manager_no_desk_events, D == deny) :-
    ap(access(manager, see_event(task), D, _)).
test(anyone_brakes, D-R == allow-anyone_may_brake) :-
    ap(access(kim, brake, D, R)).
test(staff_no_start, D == deny) :-
    ap(access(kim, start, D, _)).
test(text_request, T == "only the secretary may ask for deliveries") :-
    ap(refusal_text(requester_may_request, request(deliverObject, lee), T)).

:- end_tests(access_policy).
