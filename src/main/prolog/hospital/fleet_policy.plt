% plunit tests for fleet_policy.P: which robot of the fleet holds which request, and the policy's words.
:- begin_tests(fleet_policy).

reqs([request(1, guidePatient, p02, p03, femaleWard, maleWard, none),
      request(2, deliverMedicine, n01, p02, nursesRoom, femaleWard, none),
      request(3, guidePatient, d01, p03, doctorsRoom, vipCabin, none)]).

travel([travel(nursesRoom, femaleWard, 20), travel(westCorridorRight, femaleWard, 15),
        travel(femaleWard, maleWard, 14), travel(nursesRoom, doctorsRoom, 14),
        travel(westCorridorRight, doctorsRoom, 12), travel(femaleWard, doctorsRoom, 9),
        travel(doctorsRoom, vipCabin, 40), travel(maleWard, doctorsRoom, 15)]).

both_ready([robot(r1, ready, nursesRoom, 0), robot(r2, ready, westCorridorRight, 0)]).

test(decided_in_the_settings_priority_order, Order == [3, 2, 1]) :-
    reqs(Rs), both_ready(Bs), travel(T),
    fleet_policy:assignment(Rs, Bs, T, Ds),
    findall(Id, member(decide(Id, _, _, _), Ds), Order).

test(medicine_goes_to_the_robot_with_the_locked_drawer, R == r1) :-
    reqs(Rs), both_ready(Bs), travel(T),
    fleet_policy:assignment(Rs, Bs, T, Ds),
    memberchk(decide(2, R, _, _), Ds).

test(the_robot_that_reaches_the_start_first, R-Reach == r2-12) :-
    reqs(Rs), both_ready(Bs), travel(T),
    fleet_policy:assignment(Rs, Bs, T, Ds),
    memberchk(decide(3, R, Reach, _), Ds).

test(what_a_robot_was_given_counts, R-Reach == r1-20) :-
    % r2 took request 3 (12 s there, 40 s to the VIP Cabin): request 1 goes to r1, which reaches it in 20 s.
    reqs(Rs), both_ready(Bs), travel(T),
    fleet_policy:assignment(Rs, Bs, T, Ds),
    memberchk(decide(1, R, Reach, _), Ds).

test(no_robot_may_take_locked_medicine_when_r1_is_stopped,
     W == "no robot may take request 2 now: r1 is stopped (a fault); r2 has no locked drawer") :-
    reqs(Rs), travel(T),
    fleet_policy:assignment(Rs, [robot(r1, stopped("a fault"), nursesRoom, 0), robot(r2, ready, westCorridorRight, 0)], T, Ds),
    memberchk(decide(2, none, _, P), Ds),
    fleet_policy:decision_words(decide(2, none, 0, P), W).

test(the_words_say_why_the_other_robot_was_passed_over,
     W == "request 3 went to r2: r1 would reach it in about 14 s; r2 reaches the start in about 12 s") :-
    reqs(Rs), both_ready(Bs), travel(T),
    fleet_policy:assignment(Rs, Bs, T, Ds),
    memberchk(decide(3, R, Reach, P), Ds),
    fleet_policy:decision_words(decide(3, R, Reach, P), W).

test(medicine_under_way_stays, [true(What == stay)]) :-
    fleet_policy:under_way_when_stopped(deliverMedicine, What).

test(a_guided_patient_is_handed_on, [true(What == hand_on)]) :-
    fleet_policy:under_way_when_stopped(guidePatient, What).

:- end_tests(fleet_policy).
