/*  bench_breakdown.pl -- where the office plan's time goes (benchmark support).

    Not a policy module.  For each facts file given (person/6, object/5,
    room/1 terms, as `kbh bench planner' generates them), times each step of
    the full plan alone and counts its inferences, so that the README's
    Performance section can say which rule grows faster than n log n.
    The facts files: `kbh bench planner --keep-kbs DIR' leaves them in DIR.

    Usage:
        swipl src/main/prolog/bench/bench_breakdown.pl -- PolicyDir Facts.P...
*/
:- module(bench_breakdown, []).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- prolog_load_context(directory, D),
   atom_concat(D, '/../kbh_loader', L), use_module(L),
   atom_concat(D, '/../kbh_java', J), use_module(J).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, [Dir|Files]),
    kbh_load_policy_dir(Dir, []),
    format("facts,persons,objects,urgent_rcvrs,regular_rcvrs,step,inferences,ms~n"),
    forall(member(F, Files), breakdown(F)).

step(confid_delivery,       policy_confid_delivery:confid_delivery(_)).
step(urgent_delivery_list,  policy_urgent_delivery:urgent_delivery_list(_)).
step(regular_delivery_list, policy_regular_delivery:regular_delivery_list(_)).
step(remove_duplicates,     ( policy_urgent_delivery:urgent_delivery_list(U),
                              policy_regular_delivery:regular_delivery_list(R),
                              append(U, R, A), kbh_lists:remove_duplicates(A, _) )).
step(delivery_list,         plan_obj_delivery:delivery_list(_)).
step(delivery_location,     plan_obj_delivery:delivery_location(_)).

breakdown(File) :-
    read_file_to_terms(File, Facts, []),
    partition([F]>>(F = person(_,_,_,_,_,_)), Facts, Ps, Rest),
    partition([F]>>(F = object(_,_,_,_,_)), Rest, Os, Rs),
    kbh_replace_facts(person_facts, person/6, Ps),
    kbh_replace_facts(object_facts, object/5, Os),
    kbh_replace_facts(room_facts, room/1, Rs),
    length(Ps, NP), length(Os, NO),
    policy_urgent_delivery:urgent_delivery_list(UL), length(UL, NU),
    policy_regular_delivery:regular_delivery_list(RL), length(RL, NR),
    file_base_name(File, Base),
    forall(step(Name, Goal),
           ( once(Goal),                              % warm the indexes
             statistics(inferences, I0), statistics(cputime, T0),
             once(Goal),
             statistics(cputime, T1), statistics(inferences, I1),
             I is I1 - I0 - 1, Ms is (T1 - T0) * 1000,
             format("~w,~w,~w,~w,~w,~w,~w,~3f~n", [Base, NP, NO, NU, NR, Name, I, Ms]) )).
