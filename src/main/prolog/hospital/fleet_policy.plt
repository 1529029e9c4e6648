% plunit tests for fleet_policy.P: which robot of the fleet holds which request, and the policy's words.
:- begin_tests(fleet_policy).

reqs([request(1, guidePatient, p02, p03, femaleWard, maleWard, none),
      request(2, deliverMedicine, n01, p02, nursesRoom, femaleWard, none),
      request(3, guidePatient, d01, p03, doctorsRoom, vipCabin, none)]).

travel([travel(nursesRoom, femaleWard, 20), travel(westCorridorRight, femaleWard, 15),
        travel(femaleWard, maleWard, 14), travel(nursesRoom, doctorsRoom, 14),
        travel(westCorridorRight, doctorsRoom, 12), travel(femaleWard, doctorsRoom, 9),
        travel(doctorsRoom, vipCabin, 40), travel(maleWard, doctorsRoom, 15)]).

both_ready([robot(r1, ready, at(nursesRoom, 0), []), robot(r2, ready, at(westCorridorRight, 0), [])]).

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
    fleet_policy:assignment(Rs, [robot(r1, stopped("a fault"), at(nursesRoom, 0), []), robot(r2, ready, at(westCorridorRight, 0), [])], T, Ds),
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

test(medicine_under_way_is_not_handed_on, [fail]) :-
    % asked as Java asks it, with the answer given
    fleet_policy:under_way_when_stopped(deliverMedicine, hand_on).

test(free_after_the_latest_to_end_of_what_it_serves_first, R-Reach == r2-69) :-
    % r1 holds a doctor's request ending at 300 s listed before a nurse's ending at 60 s: a regular patient's
    % request waits for both, so r1 is free at 300 s (not 60 s); r2 at 60 s + 9 s.
    travel(T),
    fleet_policy:assignment([request(9, guidePatient, p05, p03, doctorsRoom, vipCabin, none)],
        [robot(r1, ready, at(nursesRoom, 0), [held(5, d01, femaleWard, 300), held(6, n01, femaleWard, 60)]),
         robot(r2, ready, at(westCorridorRight, 10), [held(7, d01, femaleWard, 60)])], T, Ds),
    Ds = [decide(9, R, Reach, _)].

test(a_guided_patient_is_handed_on, [true(What == hand_on)]) :-
    fleet_policy:under_way_when_stopped(guidePatient, What).

test(a_doctor_goes_to_the_robot_that_serves_it_first, R-Reach == r2-22) :-
    % r1 holds a doctor's request to 200 s: the new doctor's waits behind it (same rank, first come). r2 holds
    % patients' requests to 300 s, which the doctor's goes before: r2 starts on it at 10 s, 12 s away. By all
    % each holds, r1 (209 s) would win over r2 (309 s).
    travel(T),
    fleet_policy:assignment([request(9, guidePatient, d01, p03, doctorsRoom, vipCabin, none)],
        [robot(r1, ready, at(nursesRoom, 0), [held(5, d01, femaleWard, 200)]),
         robot(r2, ready, at(westCorridorRight, 10), [held(6, p02, maleWard, 120), held(7, p04, femaleWard, 300)])],
        T, Ds),
    Ds = [decide(9, R, Reach, _)].

test(a_regular_patient_waits_behind_what_a_robot_holds, R-Reach == r2-69) :-
    % a regular patient's request: r1 is free after its two regular patients' at 200 s (+ 9 s); r2 after its
    % doctor's at 60 s (+ 9 s).
    travel(T),
    fleet_policy:assignment([request(9, guidePatient, p05, p03, doctorsRoom, vipCabin, none)],
        [robot(r1, ready, at(nursesRoom, 0), [held(5, p02, maleWard, 120), held(6, p04, femaleWard, 200)]),
         robot(r2, ready, at(westCorridorRight, 10), [held(7, d01, femaleWard, 60)])], T, Ds),
    Ds = [decide(9, R, Reach, _)].

test(a_doctor_jumps_a_robots_queue_of_patients, R-Reach == r1-14) :-
    % r1 holds only patients' requests: it serves the doctor first, from where its work starts (14 s away).
    travel(T),
    fleet_policy:assignment([request(9, guidePatient, d01, p03, doctorsRoom, vipCabin, none)],
        [robot(r1, ready, at(nursesRoom, 0), [held(5, p02, maleWard, 120), held(6, p04, femaleWard, 200)]),
         robot(r2, ready, at(westCorridorRight, 10), [held(7, d01, femaleWard, 60), held(8, n01, maleWard, 100)])],
        T, Ds),
    Ds = [decide(9, R, Reach, _)].

:- end_tests(fleet_policy).
