% plunit tests for lib/kbh_tasks.pl (no Task-Procedure Base loaded: kinds unknown, so no hand-overs)
:- begin_tests(kbh_tasks).

nobody_met(_, _) :- fail.

test(no_kinds_no_handovers, T == [task(desk, "take it", none, none), task(room, "hand it", none, none)]) :-
    kbh_tasks:request_task_list(s, by, for, [task(desk, "take it"), task(room, "hand it")],
                                plunit_kbh_tasks:nobody_met, T).

:- end_tests(kbh_tasks).
