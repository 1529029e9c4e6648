% plunit tests for service_plan.P: [From,To|...] location ids in plan order
:- begin_tests(service_plan, [setup(fixture)]).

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

test(phase1, L == [101,109,109,110]) :-
    phase1(Rs), reqs(Rs), service_plan:service_plan(L).
test(phase1_names, L == [nursesRoom,femaleWard,femaleWard,maleWard]) :-
    phase1(Rs), reqs(Rs), service_plan:service_plan_string(L).
test(phase2_doctor_first, L == [102,111,101,109,109,110]) :-
    phase2(Rs), reqs(Rs), service_plan:service_plan(L).
% request 2 (patient p02's deliverMedicine) is refused by may_request/2;
% before that policy: [101,110,1001,110,101,109,110,101] (PORTING.md)
test(thesis_sample, L == [101,110,1001,110,110,101]) :-
    thesis_requests(Rs), reqs(Rs), service_plan:service_plan(L).
test(invalid_request_does_not_break_plan, [true([L, W] == [[101,109], unknown_location(kitchen)]), nondet]) :-
    reqs([service_request(1,deliverMedicine,n01,p02,nursesRoom,femaleWard),
          service_request(2,provideInfo,p02,p02,kitchen,maleWard)]),
    service_plan:service_plan(L), service_plan:invalid_request(2, W).
test(empty, L == []) :- reqs([]), service_plan:service_plan(L).

:- end_tests(service_plan).
