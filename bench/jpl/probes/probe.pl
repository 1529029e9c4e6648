:- module(probe, [probe_load/1, probe_time/3, probe_time/5, dump_flags/1]).
:- use_module(library(lists)).
:- use_module(library(apply)).
probe_load(File) :-
    read_file_to_terms(File, Facts, []),
    partition([F]>>(F = person(_,_,_,_,_,_)), Facts, Ps, Rest),
    partition([F]>>(F = object(_,_,_,_,_)), Rest, Os, Rs),
    kbh_java:kbh_replace_facts(person_facts, person/6, Ps),
    kbh_java:kbh_replace_facts(object_facts, object/5, Os),
    kbh_java:kbh_replace_facts(room_facts, room/1, Rs),
    garbage_collect.
probe_time(Goal, N, Median) :- probe_time(Goal, N, Median, _, _).
% wall median ms, thread-cpu median ms, inferences of one run
probe_time(Goal, N, Median, CpuMedian, Inf) :-
    statistics(garbage_collection, [G0,_,GT0|_]), schedstat(R0, Q0, _), get_time(W0),
    findall(T-C-I, (between(1, N, _), statistics(inferences, I0), statistics(cputime, C0), get_time(T0),
                  \+ \+ call(Goal), get_time(T1), statistics(cputime, C1), statistics(inferences, I1),
                  T is (T1-T0)*1000, C is (C1-C0)*1000, I is I1-I0), Ts),
    schedstat(R1, Q1, _), get_time(W1), statistics(garbage_collection, [G1,_,GT1|_]),
    statistics(globalused, GU), statistics(localused, LU), statistics(trailused, TU),
    format(user_error, "loop per run: wall ~3f ms, on-cpu ~3f ms, runqueue wait ~3f ms, gcs ~1f, gc ms ~3f; used global ~w local ~w trail ~w~n", [(W1-W0)*1000/N, (R1-R0)/1e6/N, (Q1-Q0)/1e6/N, (G1-G0)/N, (GT1-GT0)/N, GU, LU, TU]),
    pairs_keys_values(Ts, TC, Is), pairs_keys_values(TC, Ws, Cs),
    med(Ws, Median), med(Cs, CpuMedian), Is = [Inf|_].
med(L, M) :- msort(L, S), length(S, Len), I is Len // 2, nth0(I, S, M).
dump_flags(File) :-
    setup_call_cleanup(open(File, write, S),
        forall((current_prolog_flag(F, V), F \== argv, F \== os_argv), format(S, "~q = ~q~n", [F, V])),
        close(S)).
schedstat(Run, Wait, Slices) :-
    read_file_to_string('/proc/thread-self/schedstat', S, []),
    split_string(S, " \n", " \n", [A,B,C|_]), maplist(number_string, [Run,Wait,Slices], [A,B,C]).
