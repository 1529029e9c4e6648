/*  bench_hospital_breakdown.pl -- where the hospital plan's time goes (benchmark support).

    Not a policy module.  For each facts file given (user/5 and
    service_request/6 terms, as `kbh bench planner --policy hospital
    --keep-kbs DIR' leaves them in DIR; an expected/2 term there is
    ignored), runs each step of planning once warm and counts its
    inferences, which the load of other work on the machine does not
    change, so that the README's Performance section can say which rule
    grows faster than n log n.

    Columns: requesters is the number of distinct users with a valid
    request; tied_pairs the number of pairs of them of the same rank (the
    comparisons a quicksort that sends equal elements to one side makes
    on ties, about k*k/2 for k users of one rank).

    Usage:
        swipl src/main/prolog/bench/bench_hospital_breakdown.pl -- PolicyDir Facts.P...
*/
:- module(bench_hospital_breakdown, []).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module(library(pairs)).
:- prolog_load_context(directory, D),
   atom_concat(D, '/../kbh_loader', L), use_module(L),
   atom_concat(D, '/../kbh_java', J), use_module(J).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, [Dir|Files]),
    kbh_load_policy_dir(Dir, []),
    format("facts,requests,users,requesters,tied_pairs,step,inferences,ms~n"),
    forall(member(F, Files), breakdown(F)).

%  step(Name, Setup, Goal): Goal is counted alone, after Setup.
step(valid_requests, true,
     forall(service_request_facts:service_request(Id,_,_,_,_,_),
            \+ sorted_service_request:invalid_request(Id, _))).
step(requesters, true, sorted_service_request:requesters(_)).
step(sort_users_by_priority, sorted_service_request:requesters(R),
     sort_users_by_priority:sort_users_by_priority(R, _)).
step(sorted_service_request, true, sorted_service_request:sorted_service_request(_)).
step(service_plan, true, service_plan:service_plan(_)).

breakdown(File) :-
    read_file_to_terms(File, Facts, []),
    include([F]>>(F = user(_,_,_,_,_)), Facts, Us),
    include([F]>>(F = service_request(_,_,_,_,_,_)), Facts, Rs),
    kbh_replace_facts(user_facts, user/5, Us),
    kbh_replace_facts(service_request_facts, service_request/6, Rs),
    length(Us, NU), length(Rs, NR),
    sorted_service_request:requesters(Requesters), length(Requesters, NQ),
    tied_pairs(Requesters, Tied),
    file_base_name(File, Base),
    forall(step(Name, Setup, Goal),
           ( once(Setup), once(Goal),                  % warm the indexes
             garbage_collect,
             statistics(inferences, I0), statistics(cputime, T0),
             once(Goal),
             statistics(cputime, T1), statistics(inferences, I1),
             I is I1 - I0 - 1, Ms is (T1 - T0) * 1000,
             format("~w,~w,~w,~w,~w,~w,~w,~3f~n", [Base, NR, NU, NQ, Tied, Name, I, Ms]),
             flush_output )).

tied_pairs(Users, Pairs) :-
    findall(Rank-U, ( member(U, Users), user_priority_policy:user_rank(U, Rank) ), Keyed),
    keysort(Keyed, Sorted),
    group_pairs_by_key(Sorted, Groups),
    aggregate_all(sum(K * (K - 1) // 2), ( member(_-G, Groups), length(G, K) ), Pairs).
