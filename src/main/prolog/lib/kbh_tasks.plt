% plunit tests for lib/kbh_tasks.pl (no Task-Procedure Base loaded: kinds unknown, so no hand-overs)
:- begin_tests(kbh_tasks).

nobody_met(_, _) :- fail.

test(no_kinds_no_handovers, T == [task(desk, "take it", none, none), task(room, "hand it", none, none)]) :-
    kbh_tasks:request_task_list(s, by, for, [task(desk, "take it"), task(room, "hand it")],
                                plunit_kbh_tasks:nobody_met, T).

:- end_tests(kbh_tasks).

:- begin_tests(kbh_tasks_waits, [setup(waits), cleanup(no_waits)]).

:- dynamic task_procedure_base:service_task_kind/3, handover_policy:handover_wait/3.

waits :-
    assertz(task_procedure_base:service_task_kind(w, 2, hand)),
    assertz(handover_policy:handover_wait(w, hand, 0)).
no_waits :-
    retractall(task_procedure_base:service_task_kind(w, _, _)),
    retractall(handover_policy:handover_wait(w, _, _)).

test(a_wait_of_no_seconds_is_a_slip_named, [throws(kbh_problem(_))]) :-
    kbh_tasks:request_task_list(w, by, for, [task(desk, "take it"), task(room, "hand it")],
                                plunit_kbh_tasks:nobody_met, _).

:- end_tests(kbh_tasks_waits).
