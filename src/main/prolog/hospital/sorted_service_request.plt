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

test(thesis_sample, L == [4,1,2,3]) :-
    thesis_requests(Rs), reqs(Rs),
    sorted_service_request:sorted_service_request(L).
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

:- end_tests(sorted_service_request).
