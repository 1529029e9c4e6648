:- module(micro, [m/6]).
:- use_module(library(time)).
t(N, G, Us) :- findall(T, (between(1, N, _), get_time(T0), \+ \+ call(G), get_time(T1), T is (T1-T0)*1e6), Ts),
    msort(Ts, S), length(S, L), I is L // 2, nth0(I, S, Us).
m(N, A, B, C, D, E) :-
    t(N, true, A), t(N, call_with_time_limit(2.0, true), B),
    t(N, policy_confid_delivery:confid_delivery(_), C),
    t(N, call_with_time_limit(2.0, policy_confid_delivery:confid_delivery(_)), D),
    t(N, (plan_obj_delivery:delivery_list(_), plan_obj_delivery:delivery_location(_)), E).
