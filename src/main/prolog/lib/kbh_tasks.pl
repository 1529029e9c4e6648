/*  kbh_tasks.pl -- the tasks of a request, each a hand-over or not.

    Part of the shared library (src/main/prolog/lib/).  A setting's
    contract (setting_contract.P) gives each task of a request with its
    kind (the Task-Procedure Base's service_task_kind/3: take, hand, meet,
    ...) and, when something changes hands there, with whom.  Which kinds
    are hand-overs is the hand-over policy's answer (handover_wait/3 gives
    the task a wait); a folder without a hand-over policy has the thesis's
    one hand-over, the hand.
*/
:- module(kbh_tasks, [request_task_list/6]).
%  A hand-over wait that is no positive number is the KBA's slip, not "no
%  hand-over": request_task_list/6 then throws kbh_problem(Text), which the
%  setting contract answers as problem(Text).
:- use_module(library(lists)).
:- meta_predicate request_task_list(+, +, +, +, 2, -).

%! request_task_list(+Service, +By, +For, +Steps, :MetAt, -Tasks) is det.
%  Steps is the procedure as task(Place, Purpose) terms; Tasks is each as
%  task(Place, Purpose, Kind, With): Kind the task's kind or none; With
%  whom the goods or the person change hands with there, or none when the
%  task is no hand-over.  With is whom call(MetAt, TaskNo, P) names (the
%  setting's attendance), else the requester at the first task and the
%  person served at the last.
request_task_list(S, By, For, Steps, MetAt, Tasks) :-
    length(Steps, N),
    findall(task(Place, Purpose, Kind, With),
            ( nth1(I, Steps, task(Place, Purpose)),
              task_kind(S, I, Kind),
              (   hand_over(S, Kind)
              ->  (   call(MetAt, I, P) -> With = P
                  ;   I =:= N -> With = For
                  ;   With = By
                  )
              ;   With = none
              ) ),
            Tasks).

task_kind(S, I, K) :-
    current_predicate(task_procedure_base:service_task_kind/3),
    task_procedure_base:service_task_kind(S, I, K0), !,
    K = K0.
task_kind(_, _, none).

hand_over(_, none) :- !, fail.
hand_over(S, K) :-
    current_predicate(handover_policy:handover_wait/3), !,
    handover_policy:handover_wait(S, K, W), !,
    (   number(W), W > 0
    ->  true
    ;   format(string(T), "handover_wait/3 gave ~q seconds for the ~w task of ~w; it must be a number above 0",
               [W, K, S]),
        throw(kbh_problem(T))
    ).
hand_over(_, hand).
