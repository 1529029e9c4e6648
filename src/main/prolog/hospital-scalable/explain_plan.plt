% plunit tests for explain_plan.P (hospital)
:- begin_tests(explain_plan, [setup(fixture)]).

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

test(phase1, Ls == [
    "request 2 (deliverMedicine by n01, nursesRoom->femaleWard) first: A. Mim (nurse, rank 201) has the highest priority of the requesters (user priority policy)",
    "request 1 (provideInfo by p02, femaleWard->maleWard): A. Mim (nurse, rank 201) before B. Park (patient, rank 321): user priority policy"]) :-
    phase1(Rs), reqs(Rs), explain_plan:explain_plan(Ls).
test(steps_name_their_requests, Ids == [3, 2, 1]) :-
    phase2(Rs), reqs(Rs), explain_plan:explanation(Steps),
    findall(Id, member(step(Id, _), Steps), Ids).
test(steps_and_lines_agree, Ts == Ls) :-
    phase2(Rs), reqs(Rs), explain_plan:explanation(Steps), explain_plan:explain_plan(Ls),
    findall(T, member(step(_, T), Steps), Ts).
test(phase2_doctor_before_nurse, L2 == "request 2 (deliverMedicine by n01, nursesRoom->femaleWard): A. Matin (doctor, rank 101) before A. Mim (nurse, rank 201): user priority policy") :-
    phase2(Rs), reqs(Rs), explain_plan:explain_plan([_, L2, _]).
test(same_user_and_same_rank, Ls == [
    "request 1 (provideInfo by p02, femaleWard->maleWard) first: B. Park (patient, rank 321) has the highest priority of the requesters (user priority policy)",
    "request 2 (provideInfo by p04, maleWard->nursesRoom): B. Park (patient, rank 321) and D. Roy (patient, rank 321) have the same rank, request 1 before 2, first come first served",
    "request 3 (provideInfo by p04, maleWard->vipCabin): same user as request 2, 2 before 3, first come first served",
    "request 4 (provideInfo by x9, maleWard->vipCabin) not planned: unknown user 'x9': the user database has no such person"]) :-
    reqs([service_request(1,provideInfo,p02,p02,femaleWard,maleWard),
          service_request(2,provideInfo,p04,p04,maleWard,nursesRoom),
          service_request(3,provideInfo,p04,p04,maleWard,vipCabin),
          service_request(4,provideInfo,x9,p04,maleWard,vipCabin)]),
    explain_plan:explain_plan(Ls).

:- end_tests(explain_plan).
