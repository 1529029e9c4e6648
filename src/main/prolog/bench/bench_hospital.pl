/*  bench_hospital.pl -- the hospital planner benchmark run by the swipl command alone.

    Not a policy module: the `swipl' backend of `kbh bench planner --policy
    hospital' (issue 16, item 3).  It loads a hospital Policy-Base with
    kbh_loader, then for every point swaps in the EDB that Java generated (a
    facts file of user/5 and service_request/6 terms, and one
    expected(SortedRequests, ServicePlan) term: the plain Java floor's
    answer), checks that the Policy-Base refuses no request and gives the
    floor's answer, and times the point's goal with the same repetition rule
    as the Java side (bench_sampler.pl).  One process runs the whole sweep.

    Usage:
        swipl src/main/prolog/bench/bench_hospital.pl -- PolicyDir PointsFile
              WarmReps WarmSecs MinReps MinSecs MaxSecs FloorReps MaxReps

    PointsFile holds terms point(Set, Requests, Users, FactsFile); Set is
    plan or plan_checked (set_goal/2 below).
    Output, one CSV line per point on stdout:
        set,requests,users,swipl,reps,median_ms,p95_ms
    A point whose answer differs from the floor's stops the run (exit 3),
    naming the point on standard error.
*/
:- module(bench_hospital, []).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).

:- prolog_load_context(directory, D),
   atom_concat(D, '/../kbh_loader', L), use_module(L),
   atom_concat(D, '/../kbh_java', J), use_module(J),
   atom_concat(D, '/bench_sampler', S), use_module(S).

:- initialization(main, main).

main :-
    driver_start('bench_hospital.pl', PointsFile, Budget),
    read_file_to_terms(PointsFile, Points, []),
    forall(member(P, Points), run_point(P, Budget)).

%! set_goal(?Set, -Goal) is nondet.
%  What each set times: plan is the two goals the hospital KB Planner
%  asks to plan; plan_checked asks first, for every request, why it
%  would be refused, as HospitalPlanner.plan() does (there one KB Planner
%  call per request).
set_goal(plan, ( sorted_service_request:sorted_service_request(_),
                 service_plan:service_plan(_) )).
set_goal(plan_checked,
         ( forall(service_request_facts:service_request(Id,_,_,_,_,_),
                  ignore(( sorted_service_request:invalid_request(Id, Why),
                           sorted_service_request:reason_text(Why, _) ))),
           sorted_service_request:sorted_service_request(_),
           service_plan:service_plan(_) )).

run_point(point(Set, Requests, Users, FactsFile), Budget) :-
    set_goal(Set, Goal),
    read_file_to_terms(FactsFile, Facts, []),
    partition([F]>>(F = user(_,_,_,_,_)), Facts, Us, Rest),
    partition([F]>>(F = service_request(_,_,_,_,_,_)), Rest, Rs, [expected(Ids, Locs)]),
    kbh_replace_facts(user_facts, user/5, Us),
    kbh_replace_facts(service_request_facts, service_request/6, Rs),
    check_point(Set, Requests, Ids, Locs),
    garbage_collect,
    measure(Goal, Budget, Reps, Median, P95),
    format("~w,~w,~w,swipl,~w,~6f,~6f~n", [Set, Requests, Users, Reps, Median, P95]),
    flush_output.

%  The Policy-Base must refuse none of the generated requests and give the
%  Java floor's order and locations: a benchmark of a wrong answer is no
%  benchmark.
check_point(Set, Requests, Ids, Locs) :-
    aggregate_all(count, sorted_service_request:invalid_request(_, _), Refused),
    sorted_service_request:sorted_service_request(PIds),
    service_plan:service_plan(PLocs),
    (   Refused =:= 0, PIds == Ids, PLocs == Locs
    ->  true
    ;   format(user_error, "~w, ~w requests: the Policy-Base refuses ~w request(s) or its answer differs from the Java floor's~n",
               [Set, Requests, Refused]),
        halt(3)
    ).
