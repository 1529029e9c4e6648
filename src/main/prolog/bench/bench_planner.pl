/*  bench_planner.pl -- the planner benchmark run by the swipl command alone.

    Not a policy module: the `swipl' backend of `kbh bench planner'
    (section 5.4, Figs. 5.4-1 and 5.4-2).  It loads the office Policy-Base
    with kbh_loader, then for every point of the sweep swaps in the EDB that
    Java generated (a facts file of person/6, object/5 and room/1 terms) and
    times the point's goal, with the same adaptive repetition rule as the
    Java side.  One process runs the whole sweep.

    Usage:
        swipl src/main/prolog/bench/bench_planner.pl -- PolicyDir PointsFile
              WarmReps WarmSecs MinReps MinSecs MaxSecs FloorReps MaxReps

    PointsFile holds terms point(Set, Persons, Objects, FactsFile, Goal).
    Output, one CSV line per point on stdout:
        set,persons,objects,swipl,reps,median_ms,p95_ms

    With PointsFile `-' the driver prints `ready' once the Policy-Base is
    loaded, then reads one point term at a time from standard input and
    answers each with its CSV line, until end of file: the Java side runs
    each point through JPL and through this driver one right after the
    other, so that both see the same machine (a shared machine's speed
    drifts over a sweep of minutes).
*/
:- module(bench_planner, []).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- prolog_load_context(directory, D),
   atom_concat(D, '/../kbh_loader', L), use_module(L),
   atom_concat(D, '/../kbh_java', J), use_module(J),
   atom_concat(D, '/bench_sampler', S), use_module(S).

:- initialization(main, main).

main :-
    driver_start('bench_planner.pl', PointsFile, Budget),
    (   PointsFile == '-'
    ->  format("ready~n", []), flush_output,
        serve_points(Budget)
    ;   read_file_to_terms(PointsFile, Points, []),
        forall(member(P, Points), run_point(P, Budget))
    ).

serve_points(Budget) :-
    read_term(user_input, P, []),
    (   P == end_of_file
    ->  true
    ;   run_point(P, Budget),
        serve_points(Budget)
    ).

run_point(point(Set, Persons, Objects, FactsFile, Goal), Budget) :-
    read_file_to_terms(FactsFile, Facts, []),
    partition([F]>>(F = person(_,_,_,_,_,_)), Facts, Ps, Rest),
    partition([F]>>(F = object(_,_,_,_,_)), Rest, Os, Rs),
    kbh_replace_facts(person_facts, person/6, Ps),
    kbh_replace_facts(object_facts, object/5, Os),
    kbh_replace_facts(room_facts, room/1, Rs),
    garbage_collect,
    measure(Goal, Budget, Reps, Median, P95),
    format("~w,~w,~w,swipl,~w,~6f,~6f~n", [Set, Persons, Objects, Reps, Median, P95]),
    flush_output.
