% plunit tests for sorted_service_request.P: all accepted requests planned
:- begin_tests(sorted_service_request, [setup(fixture)]).

users :-
    retractall(user_facts:user(_,_,_,_,_)),
    forall(member(U, [user(d01,'A. Matin',doctor,'Medical Officer',doctorsRoom),
                      user(n01,'A. Mim',nurse,'Senior Nurse',nursesRoom),
                      user(p01,'A. Kim',patient,'Emergency Patient',intensiveCareUnit),
                      user(p02,'B. Park',patient,'Regular Patient',femaleWard),
                      user(p03,'C. Lee',patient,'VIP Patient',vipCabin),
                      user(p04,'D. Roy',patient,'Regular Patient',maleWard),
                      user(p05,'E. Das',patient,'Regular Patient',femaleWard)]),
           assertz(user_facts:U)).

fixture :-
    users,
    retractall(location_facts:location(_)),
    forall(member(L, [nursesRoom,doctorsRoom,supportRoom,drugStore,receptionRoom,
                      intensiveCareUnit,dinningRoom,diagnosticLab,femaleWard,maleWard,
                      vipCabin,westCorridorLeft,hospitalEntrance,westCorridorMiddle,
                      westCorridorRight,hospitalExit,centerCorridorLeft,
                      centerCorridorMiddle,centerCorridorRight,eastCorridorLeft,
                      eastCorridorMiddle,eastCorridorRight]),
           assertz(location_facts:location(L))).

reqs(Rs) :-
    retractall(service_request_facts:service_request(_,_,_,_,_,_)),
    forall(member(R, Rs), assertz(service_request_facts:R)).

% thesis 5.3.2 sample requests
thesis_requests([service_request(1,guidePatient,p01,p03,westCorridorLeft,maleWard),
                 service_request(2,deliverMedicine,p02,p01,nursesRoom,femaleWard),
                 service_request(3,provideInfo,p04,p04,maleWard,nursesRoom),
                 service_request(4,deliverMedicine,n01,p03,nursesRoom,maleWard)]).
% thesis 5.3.4 phase 1: a patient's provideInfo, then a nurse's deliverMedicine
phase1([service_request(1,provideInfo,p02,p04,femaleWard,maleWard),
        service_request(2,deliverMedicine,n01,p02,nursesRoom,femaleWard)]).
% phase 2: the doctor's guidePatient arrives
phase2(Rs) :- phase1(R1), append(R1, [service_request(3,guidePatient,d01,p03,doctorsRoom,vipCabin)], Rs).

% request 2 of the sample is a patient's (p02) deliverMedicine: refused by
% may_request/2 (before that policy the answer was [4,1,2,3]; PORTING.md)
test(thesis_sample, [L, Bad] == [[4,1,3], [2-not_allowed(p02,deliverMedicine)]]) :-
    thesis_requests(Rs), reqs(Rs),
    sorted_service_request:sorted_service_request(L),
    findall(I-W, sorted_service_request:invalid_request(I, W), Bad).
test(phase1_nurse_first, L == [2,1]) :-
    phase1(Rs), reqs(Rs), sorted_service_request:sorted_service_request(L).
test(phase2_doctor_first, L == [3,2,1]) :-
    phase2(Rs), reqs(Rs), sorted_service_request:sorted_service_request(L).
test(several_requests_same_user_all_planned, L == [1,3,4,2]) :-
    reqs([service_request(1,deliverMedicine,n01,p01,nursesRoom,femaleWard),
          service_request(2,provideInfo,p02,p02,femaleWard,maleWard),
          service_request(3,deliverMedicine,n01,p02,nursesRoom,maleWard),
          service_request(4,provideInfo,n01,p03,nursesRoom,vipCabin)]),
    sorted_service_request:sorted_service_request(L).
test(same_rank_users_first_come_first_served, L == [2,1,3,4,5]) :-
    reqs([service_request(1,provideInfo,p04,p04,maleWard,nursesRoom),
          service_request(2,provideInfo,p01,p01,intensiveCareUnit,nursesRoom),
          service_request(3,provideInfo,p02,p02,femaleWard,nursesRoom),
          service_request(4,provideInfo,p04,p04,maleWard,vipCabin),
          service_request(5,provideInfo,p05,p05,femaleWard,maleWard)]),
    sorted_service_request:sorted_service_request(L).
test(requesters_by_first_request, L == [p04,p01,p02]) :-
    reqs([service_request(1,provideInfo,p04,p04,maleWard,nursesRoom),
          service_request(2,provideInfo,p01,p01,intensiveCareUnit,nursesRoom),
          service_request(3,provideInfo,p02,p02,femaleWard,nursesRoom),
          service_request(4,provideInfo,p04,p04,maleWard,vipCabin)]),
    sorted_service_request:requesters(L).
test(requester2cmdLoc_all_requests, L == [nursesRoom,femaleWard,nursesRoom,maleWard]) :-
    reqs([service_request(1,deliverMedicine,n01,p01,nursesRoom,femaleWard),
          service_request(2,deliverMedicine,n01,p02,nursesRoom,maleWard)]),
    sorted_service_request:requester2cmdLoc([n01], L).
test(no_requests, L == []) :-
    reqs([]), sorted_service_request:sorted_service_request(L).
test(invalid_left_out, [L, Bad] == [[2,1], [3-unknown_user(x9), 4-unknown_location(kitchen), 5-unknown_user(p99)]]) :-
    reqs([service_request(1,provideInfo,p02,p02,femaleWard,maleWard),
          service_request(2,deliverMedicine,n01,p02,nursesRoom,femaleWard),
          service_request(3,guidePatient,x9,p03,doctorsRoom,vipCabin),
          service_request(4,provideInfo,p04,p04,kitchen,maleWard),
          service_request(5,guidePatient,d01,p99,doctorsRoom,vipCabin)]),
    sorted_service_request:sorted_service_request(L),
    findall(I-W, sorted_service_request:invalid_request(I, W), Bad0), msort(Bad0, Bad).
test(unranked_user, Ws == [unranked_user(v01)], cleanup(users)) :-
    assertz(user_facts:user(v01,'V. Isitor',visitor,'Visitor',receptionRoom)),
    reqs([service_request(1,provideInfo,v01,p02,receptionRoom,femaleWard)]),
    findall(W, sorted_service_request:invalid_request(1, W), Ws).

test(unknown_service, [L, Ws] == [[1], [unknown_service(fetchCoffee)]]) :-
    reqs([service_request(1,provideInfo,p02,p02,femaleWard,maleWard),
          service_request(2,fetchCoffee,d01,p03,doctorsRoom,vipCabin)]),
    sorted_service_request:sorted_service_request(L),
    findall(W, sorted_service_request:invalid_request(2, W), Ws).
test(patient_may_not_order_medicine, [L, Ws] == [[2], [not_allowed(p02,deliverMedicine)]]) :-
    reqs([service_request(1,deliverMedicine,p02,p01,nursesRoom,femaleWard),
          service_request(2,guidePatient,p04,p04,maleWard,nursesRoom)]),
    sorted_service_request:sorted_service_request(L),
    findall(W, sorted_service_request:invalid_request(1, W), Ws).
test(patient_may_not_order_object, Ws == [not_allowed(p01,deliverObject)]) :-
    reqs([service_request(1,deliverObject,p01,p01,nursesRoom,intensiveCareUnit)]),
    findall(W, sorted_service_request:invalid_request(1, W), Ws).
test(staff_may_request_everything, Bad == []) :-
    findall(service_request(I,S,U,p02,nursesRoom,femaleWard),
            ( nth1(K, [guidePatient,deliverMedicine,provideInfo,deliverObject], S),
              member(U-B, [d01-0, n01-4]), I is K+B ), Rs),
    reqs(Rs), findall(I-W, sorted_service_request:invalid_request(I, W), Bad).
test(scenario_5_3_4_all_allowed, [L, Bad] == [[3,2,1], []]) :-
    phase2(Rs), reqs(Rs), sorted_service_request:sorted_service_request(L),
    findall(I-W, sorted_service_request:invalid_request(I, W), Bad).
% an unknown service is not also reported as not_allowed
test(unknown_service_by_patient, Ws == [unknown_service(fetchCoffee)]) :-
    reqs([service_request(1,fetchCoffee,p02,p02,femaleWard,maleWard)]),
    findall(W, sorted_service_request:invalid_request(1, W), Ws).

% not_for: medicine is for a patient, not for a nurse (also for oneself)
test(medicine_not_for_nurse, [L, Bad] == [[2], [1-not_for(deliverMedicine,n01), 3-not_for(guidePatient,d01)]]) :-
    reqs([service_request(1,deliverMedicine,d01,n01,nursesRoom,femaleWard),
          service_request(2,deliverObject,d01,n01,doctorsRoom,nursesRoom),
          service_request(3,guidePatient,d01,d01,doctorsRoom,vipCabin)]),
    sorted_service_request:sorted_service_request(L),
    findall(I-W, sorted_service_request:invalid_request(I, W), Bad).
% an unknown requested-for user is unknown_user only, an unknown service unknown_service only
test(not_for_only_known, Bad == [1-unknown_user(x9), 2-unknown_service(fetchCoffee)]) :-
    reqs([service_request(1,deliverMedicine,n01,x9,nursesRoom,femaleWard),
          service_request(2,fetchCoffee,n01,n01,nursesRoom,femaleWard)]),
    findall(I-W, sorted_service_request:invalid_request(I, W), Bad).

text(R, T) :- sorted_service_request:reason_text(R, T).

test(text_not_for, T == "deliverMedicine cannot be done for n01: n01 is a nurse, and deliverMedicine is for a patient") :-
    text(not_for(deliverMedicine, n01), T).
test(text_not_for_all_categories, [T == "deliverObject cannot be done for v01: v01 is a visitor, and deliverObject is for a doctor, a nurse or a patient", cleanup(users)]) :-
    assertz(user_facts:user(v01,'V. Isitor',visitor,'Visitor',receptionRoom)),
    reqs([service_request(1,deliverObject,d01,v01,doctorsRoom,receptionRoom)]),
    sorted_service_request:invalid_request(1, W),
    text(W, T).
test(text_not_for_unknown_service, T == "fetchCoffee cannot be done for d01: d01 is a doctor, and fetchCoffee is for no user category") :-
    text(not_for(fetchCoffee, d01), T).
test(text_no_task_procedure, T == "the Task-Procedure Base has no task procedure for sing nor for a service it is-a (add a task_procedure/7 clause, or an is_a/2 parent, in task_procedure_base.P)") :-
    text(no_task_procedure(sing), T).
test(text_task_count, T == "the task procedure of tour has 3 task(s), but service_plan/1 plans two locations (From, To) per request") :-
    text(task_count(tour, 3), T).
% every bundled service has a two-task procedure: none of them is refused for it
test(bundled_services_have_procedures, Bad == []) :-
    reqs([service_request(1,guidePatient,d01,p03,doctorsRoom,vipCabin),
          service_request(2,deliverMedicine,n01,p02,nursesRoom,femaleWard),
          service_request(3,provideInfo,p02,p03,femaleWard,maleWard),
          service_request(4,deliverObject,d01,n01,doctorsRoom,nursesRoom)]),
    findall(I-W, ( sorted_service_request:invalid_request(I, W),
                   ( W = no_task_procedure(_) ; W = task_count(_, _) ) ), Bad).
test(text_not_for_det, N == 1) :-
    aggregate_all(count, text(not_for(guidePatient, d01), _), N).

test(text_unknown_user, T == "unknown user 'x9': the user database has no such person") :-
    text(unknown_user(x9), T).
test(text_unranked_user, [T == "unranked user 'v01' (a visitor, Visitor): the user priority policy gives this user no rank", cleanup(users)]) :-
    assertz(user_facts:user(v01,'V. Isitor',visitor,'Visitor',receptionRoom)),
    text(unranked_user(v01), T).
test(same_place_refused, Bad == [1-same_place(femaleWard,femaleWard), 2-same_place(westCorridorLeft,hospitalEntrance)]) :-
    reqs([service_request(1,provideInfo,p02,p03,femaleWard,femaleWard),
          service_request(2,guidePatient,d01,p03,westCorridorLeft,hospitalEntrance),
          service_request(3,provideInfo,p02,p03,femaleWard,maleWard)]),
    findall(R-W, ( sorted_service_request:invalid_request(R, W), W = same_place(_, _) ), Bad).
test(text_same_place, [T1, T2] == ["from and to are both femaleWard: the robot would not move; name two places",
        "westCorridorLeft and hospitalEntrance are one place (location 1001): the robot would not move; name two places"]) :-
    text(same_place(femaleWard, femaleWard), T1),
    text(same_place(westCorridorLeft, hospitalEntrance), T2).
test(text_unknown_location, T == "unknown location 'kitchen': the location database has no such place") :-
    text(unknown_location(kitchen), T).
test(text_unknown_service, T == "unknown service 'fetchCoffee': the robot provides guidePatient, deliverMedicine, provideInfo, deliverObject") :-
    text(unknown_service(fetchCoffee), T).
test(text_not_allowed, T == "p02 (a patient) may not request deliverMedicine: only a doctor or a nurse may") :-
    text(not_allowed(p02, deliverMedicine), T).
% derived from the rules: every category with the right is named
test(text_not_allowed_derived, [T == "v01 (a visitor) may not request provideInfo: only a doctor, a nurse or a patient may", cleanup(users)]) :-
    assertz(user_facts:user(v01,'V. Isitor',visitor,'Visitor',receptionRoom)),
    text(not_allowed(v01, provideInfo), T).
test(text_not_allowed_nurse_name, [T == "z01 (a nurse) may not request fetchCoffee: no user category may", cleanup(users)]) :-
    assertz(user_facts:user(z01,'Z. Zed',nurse,'Trainee Nurse',nursesRoom)),
    text(not_allowed(z01, fetchCoffee), T).
test(text_is_string_for_every_reason) :-
    reqs([service_request(1,fetchCoffee,x9,p99,kitchen,attic),
          service_request(2,deliverMedicine,p02,p01,nursesRoom,femaleWard)]),
    forall(sorted_service_request:invalid_request(_, W),
           ( text(W, T), string(T) )).
test(text_det, N == 1) :-
    aggregate_all(count, text(not_allowed(p02, deliverMedicine), _), N).

% hospital-scalable: a request id used twice goes through invalid_request/2
% itself, which looks at both requests, as hospital/ does: id 2 is valid
% as p04's provideInfo but refused as p02's deliverMedicine, so it is left
% out; id 3, twice the same valid request, is planned once.
test(request_id_used_twice, [L, Bad] == [[1,3], [2-not_allowed(p02,deliverMedicine)]]) :-
    reqs([service_request(1,provideInfo,p01,p01,intensiveCareUnit,nursesRoom),
          service_request(2,provideInfo,p04,p04,maleWard,nursesRoom),
          service_request(2,deliverMedicine,p02,p01,nursesRoom,femaleWard),
          service_request(3,provideInfo,p05,p05,femaleWard,maleWard),
          service_request(3,provideInfo,p05,p05,femaleWard,maleWard)]),
    sorted_service_request:sorted_service_request(L),
    findall(I-W, sorted_service_request:invalid_request(I, W), Bad).
% every reason leaves its request out, and only that one
test(each_reason_left_out, L == [9,1]) :-
    reqs([service_request(1,provideInfo,p02,p02,femaleWard,maleWard),
          service_request(2,provideInfo,x9,p02,femaleWard,maleWard),
          service_request(3,provideInfo,p02,p99,femaleWard,maleWard),
          service_request(4,provideInfo,p02,p02,kitchen,maleWard),
          service_request(5,provideInfo,p02,p02,femaleWard,kitchen),
          service_request(6,provideInfo,p02,p02,westCorridorLeft,hospitalEntrance),
          service_request(7,dance,n01,p02,femaleWard,maleWard),
          service_request(8,deliverMedicine,p02,p02,femaleWard,maleWard),
          service_request(10,guidePatient,n01,d01,femaleWard,maleWard),
          service_request(9,deliverObject,n01,d01,femaleWard,maleWard)]),
    sorted_service_request:sorted_service_request(L).

:- end_tests(sorted_service_request).
