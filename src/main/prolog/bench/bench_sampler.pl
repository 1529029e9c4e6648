/*  bench_sampler.pl -- the repetition rule of the benchmarks' swipl drivers.

    Not a policy module.  The same rule as kbh.bench.Sampler on the Java
    side, so that a point run by `swipl' alone gets as many runs as through
    JPL.  Used by bench_planner.pl (office) and bench_hospital.pl.
*/
:- module(bench_sampler, [measure/5, driver_start/3]).
:- use_module(library(lists)).
:- use_module(library(apply)).

%! driver_start(+Script, -PointsFile, -Budget) is det.
%  The start of a swipl benchmark driver: reads its command line
%  (-- PolicyDir PointsFile and the seven numbers of the repetition rule)
%  and loads the Policy-Base folder; halts with exit 2 and a line on
%  standard error when the command line or the folder is wrong.
driver_start(Script, PointsFile, Budget) :-
    current_prolog_flag(argv, Argv),
    (   Argv = [Dir, PointsFile | Nums], length(Nums, 7)
    ->  maplist([A,N]>>atom_number(A, N), Nums,
                [WarmReps, WarmSecs, MinReps, MinSecs, MaxSecs, FloorReps, MaxReps])
    ;   format(user_error, "usage: swipl ~w -- PolicyDir PointsFile WarmReps WarmSecs MinReps MinSecs MaxSecs FloorReps MaxReps~n", [Script]),
        halt(2)
    ),
    kbh_loader:kbh_load_policy_dir(Dir, Errors),
    (   Errors == [] -> true
    ;   forall(member(E, Errors), format(user_error, "~w~n", [E])), halt(2)
    ),
    Budget = budget(WarmReps, WarmSecs, MinReps, MinSecs, MaxSecs, FloorReps, MaxReps).

%! measure(+Goal, +Budget, -Reps, -MedianMs, -P95Ms) is det.
%  Budget is budget(WarmReps, WarmSecs, MinReps, MinSecs, MaxSecs,
%  FloorReps, MaxReps).  Warm-up: WarmReps runs or WarmSecs, whichever
%  comes first (at least one).  Then run until (Reps >= MinReps and
%  MinSecs elapsed), or (MaxSecs elapsed and Reps >= FloorReps), or
%  Reps = MaxReps.  Each run is timed alone with get_time/1 (wall clock,
%  as Java's System.nanoTime).  A run of Goal that fails throws
%  error(goal_failed(Goal), _).
:- meta_predicate measure(0, +, -, -, -).
measure(Goal, budget(WR, WS, MinR, MinS, MaxS, FloorR, MaxR), Reps, Median, P95) :-
    get_time(W0),
    warm(Goal, WR, WS, W0, 0),
    get_time(T0),
    sample(Goal, T0, 0, MinR, MinS, MaxS, FloorR, MaxR, [], Times),
    length(Times, Reps),
    msort(Times, Sorted),
    median(Sorted, Reps, Median),
    Rank is max(1, ceiling(0.95 * Reps)),
    nth1(Rank, Sorted, P95).

warm(Goal, WR, WS, W0, N) :-
    run(Goal, _),
    N1 is N + 1,
    get_time(Now),
    (   ( N1 >= WR ; Now - W0 >= WS ) -> true
    ;   warm(Goal, WR, WS, W0, N1)
    ).

sample(Goal, T0, N, MinR, MinS, MaxS, FloorR, MaxR, Acc, Times) :-
    run(Goal, Ms),
    N1 is N + 1,
    get_time(Now),
    E is Now - T0,
    (   ( N1 >= MinR, E >= MinS ; E >= MaxS, N1 >= FloorR ; N1 >= MaxR )
    ->  Times = [Ms|Acc]
    ;   sample(Goal, T0, N1, MinR, MinS, MaxS, FloorR, MaxR, [Ms|Acc], Times)
    ).

run(Goal, Ms) :-
    copy_term(Goal, G),
    get_time(T0),
    (   call(G) -> true ; throw(error(goal_failed(Goal), _)) ),
    get_time(T1),
    Ms is (T1 - T0) * 1000.

median(Sorted, N, M) :-
    (   N mod 2 =:= 1
    ->  I is N // 2 + 1, nth1(I, Sorted, M)
    ;   I is N // 2, nth1(I, Sorted, A), J is I + 1, nth1(J, Sorted, B), M is (A + B) / 2
    ).
