% plunit tests for task_procedure_base.P (hospital)
:- begin_tests(task_procedure_base).

tpb(G) :- call(task_procedure_base:G).

test(services, Ss == [guidePatient, deliverMedicine, provideInfo, deliverObject]) :-
    findall(S, tpb(service(S)), Ss).
test(is_a, Ps == [deliverMedicine-deliverObject]) :-
    findall(S-P, tpb(is_a(S, P)), Ps).
test(chain_medicine, C == [deliverMedicine, deliverObject]) :-
    tpb(service_chain(deliverMedicine, C)).
test(chain_root, C == [guidePatient]) :-
    tpb(service_chain(guidePatient, C)).
test(chain_unknown, C == [fetchCoffee]) :-
    tpb(service_chain(fetchCoffee, C)).
test(chain_not_atom, [error(type_error(atom, 42))]) :-
    tpb(service_chain(42, _)).
test(chain_unbound, [error(instantiation_error)]) :-
    tpb(service_chain(_, _)).
test(chain_det, N == 1) :-
    aggregate_all(count, tpb(service_chain(deliverMedicine, _)), N).
test(words, Ws == ["guide patient", "deliver medicine", "provide info", "deliver object"]) :-
    findall(W, ( tpb(service(S)), tpb(service_words(S, W)) ), Ws).
test(words_default, W == "fetchCoffee") :-
    tpb(service_words(fetchCoffee, W)).
test(console_words, Ws == [guide-guidePatient, medicine-deliverMedicine, info-provideInfo, object-deliverObject]) :-
    findall(W-S, tpb(console_word(W, S)), Ws).
test(console_word_lookup, S == deliverMedicine) :-
    tpb(console_word(medicine, S)).
test(carries, Os == [medicine, object]) :-
    findall(O, ( member(S, [deliverMedicine, deliverObject]), tpb(carries(S, O)) ), Os).
test(carries_default, O == object) :-
    tpb(carries(guidePatient, O)).
test(may_be_for_all, Ps == [guidePatient-patient, deliverMedicine-patient, provideInfo-patient,
                            deliverObject-doctor, deliverObject-nurse, deliverObject-patient]) :-
    findall(S-C, tpb(may_be_for(S, C)), Ps).
test(may_be_for_object, Cs == [doctor, nurse, patient]) :-
    findall(C, tpb(may_be_for(deliverObject, C)), Cs).
test(may_be_for_not, [fail]) :-
    tpb(may_be_for(deliverMedicine, nurse)).
test(may_be_for_unknown, [fail]) :-
    tpb(may_be_for(fetchCoffee, _)).

test(tasks_medicine, T == [task(nursesRoom, "take the medicine from n01"),
                           task(femaleWard, "hand the medicine to p02")]) :-
    tpb(service_tasks(deliverMedicine, n01, p02, nursesRoom, femaleWard, T)).
test(tasks_object, T == [task(doctorsRoom, "take the object from d01"),
                         task(nursesRoom, "hand the object to n01")]) :-
    tpb(service_tasks(deliverObject, d01, n01, doctorsRoom, nursesRoom, T)).
test(tasks_guide, T == [task(doctorsRoom, "meet p03"), task(vipCabin, "guide p03 here")]) :-
    tpb(service_tasks(guidePatient, d01, p03, doctorsRoom, vipCabin, T)).
test(tasks_info, T == [task(femaleWard, "take the notes of p02"),
                       task(maleWard, "provide the information to p03")]) :-
    tpb(service_tasks(provideInfo, p02, p03, femaleWard, maleWard, T)).
test(tasks_det, N == 1) :-
    aggregate_all(count, tpb(service_tasks(deliverMedicine, n01, p02, nursesRoom, femaleWard, _)), N).
test(tasks_none, [error(existence_error(task_procedure, fetchCoffee))]) :-
    tpb(service_tasks(fetchCoffee, d01, p03, doctorsRoom, vipCabin, _)).
test(replanning, M == task_boundary) :-
    tpb(replanning(M)).

test(task_kinds_medicine, Ks == [take, hand]) :-
    findall(K, ( member(N, [1, 2]), tpb(service_task_kind(deliverMedicine, N, K)) ), Ks).
test(task_kinds_guide, Ks == [meet, guide]) :-
    findall(K, ( member(N, [1, 2]), tpb(service_task_kind(guidePatient, N, K)) ), Ks).
test(task_kind_none, [fail]) :-
    tpb(service_task_kind(deliverObject, 3, _)).
test(task_kind_bad_index, [error(type_error(positive_integer, 0))]) :-
    tpb(service_task_kind(deliverObject, 0, _)).

:- end_tests(task_procedure_base).
