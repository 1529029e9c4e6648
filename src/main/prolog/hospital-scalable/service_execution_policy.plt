% plunit tests for service_execution_policy.P
:- begin_tests(service_execution_policy, [setup(fixture)]).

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

test(start, L == nursesRoom) :- service_execution_policy:robot_start_location(L).
test(doctor_preempts_nurse) :-
    phase2(Rs), reqs(Rs), service_execution_policy:preempts(3, 2).
test(patient_does_not_preempt_nurse, [fail]) :-
    phase2(Rs), reqs(Rs), service_execution_policy:preempts(1, 2).
test(same_rank_does_not_preempt, [fail]) :-
    reqs([service_request(1,provideInfo,p02,p02,femaleWard,maleWard),
          service_request(2,provideInfo,p04,p04,maleWard,nursesRoom)]),
    service_execution_policy:preempts(2, 1).

% service/1 is task_procedure_base's (task_procedure_base.plt)
test(may_request_matrix, M == [d01-[guidePatient,deliverMedicine,provideInfo,deliverObject],
                               n01-[guidePatient,deliverMedicine,provideInfo,deliverObject],
                               p01-[guidePatient,provideInfo],
                               p02-[guidePatient,provideInfo],
                               p03-[guidePatient,provideInfo]]) :-
    findall(U-Ss, ( member(U, [d01,n01,p01,p02,p03]),
                    findall(S, ( task_procedure_base:service(S),
                                 service_execution_policy:may_request(U, S) ), Ss) ), M).
test(patient_no_medicine, [fail]) :-
    service_execution_policy:may_request(p02, deliverMedicine).
test(unknown_user_may_not, [fail]) :-
    service_execution_policy:may_request(x9, provideInfo).
test(unknown_service_may_not, [fail]) :-
    service_execution_policy:may_request(d01, fetchCoffee).
test(unknown_category_may_not, [fail, cleanup(users)]) :-
    assertz(user_facts:user(v01,'V. Isitor',visitor,'Visitor',receptionRoom)),
    service_execution_policy:may_request(v01, provideInfo).
test(may_request_det) :-
    service_execution_policy:may_request(d01, deliverMedicine).

test(requester_may_cancel, [setup(reqs([service_request(1, guidePatient, d01, p03, doctorsRoom, vipCabin)]))]) :-
    service_execution_policy:may_cancel(d01, 1).
test(nurse_may_cancel_a_doctors, [setup(reqs([service_request(1, guidePatient, d01, p03, doctorsRoom, vipCabin)]))]) :-
    service_execution_policy:may_cancel(n01, 1).
test(patient_may_not_cancel_anothers, [fail, setup(reqs([service_request(1, guidePatient, d01, p03, doctorsRoom, vipCabin)]))]) :-
    service_execution_policy:may_cancel(p02, 1).

% the door's duplicate rule: the same request again, by any name of its places
test(duplicate_same_names, E == 1) :-
    reqs([service_request(1, deliverMedicine, n01, p04, nursesRoom, maleWard),
          service_request(2, deliverMedicine, n01, p04, nursesRoom, maleWard)]),
    service_execution_policy:duplicate_request(2, E).
test(duplicate_other_name_of_a_place, E == 1) :-
    reqs([service_request(1, guidePatient, d01, p03, westCorridorLeft, vipCabin),
          service_request(2, guidePatient, d01, p03, hospitalEntrance, vipCabin)]),
    service_execution_policy:duplicate_request(2, E).
test(not_duplicate_other_patient, fail) :-
    reqs([service_request(1, deliverMedicine, n01, p04, nursesRoom, maleWard),
          service_request(2, deliverMedicine, n01, p03, nursesRoom, maleWard)]),
    service_execution_policy:duplicate_request(2, _).
test(not_duplicate_of_a_later_one, fail) :-
    reqs([service_request(1, deliverMedicine, n01, p04, nursesRoom, maleWard),
          service_request(2, deliverMedicine, n01, p04, nursesRoom, maleWard)]),
    service_execution_policy:duplicate_request(1, _).
test(duplicate_text, T == "request 1, still outstanding, asks for this already (deliverMedicine for p04 from nursesRoom to maleWard); cancel it first to ask again") :-
    reqs([service_request(1, deliverMedicine, n01, p04, nursesRoom, maleWard),
          service_request(2, deliverMedicine, n01, p04, nursesRoom, maleWard)]),
    service_execution_policy:duplicate_text(2, 1, T).

:- end_tests(service_execution_policy).
