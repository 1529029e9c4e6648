% plunit tests for task_procedure_base.P (office)
:- begin_tests(task_procedure_base, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

objs(Os) :-
    retractall(object_facts:object(_,_,_,_,_)),
    forall(member(O, Os), assertz(object_facts:O)).

tpb(G) :- call(task_procedure_base:G).

test(services, Ss == [deliverObject]) :- findall(S, tpb(service(S)), Ss).
test(no_is_a, Ps == []) :- findall(S-P, tpb(is_a(S, P)), Ps).
test(chain, C == [deliverObject]) :- tpb(service_chain(deliverObject, C)).
test(chain_not_atom, [error(type_error(atom, 7))]) :- tpb(service_chain(7, _)).
test(words, W == "deliver object") :- tpb(service_words(deliverObject, W)).
test(words_default, W == "fetchCoffee") :- tpb(service_words(fetchCoffee, W)).
test(console_word, Ws == [object-deliverObject]) :- findall(W-S, tpb(console_word(W, S)), Ws).
test(carries, O == object) :- tpb(carries(deliverObject, O)).
test(replanning, M == round) :- tpb(replanning(M)).

test(object_tasks_urgent, T == [task(secretaryDesk, "take object 3 (Mail, urgent) for kim"),
                                task(8408, "hand object 3 (Mail, urgent) to kim")]) :-
    objs([object(3,'Mail',kim,0,1)]), tpb(object_tasks(3, T)).
test(object_tasks_kinds, Ps == ["hand object 1 (Fax, confidential) to lee",
                                "hand object 2 (Notes, regular) to park",
                                "hand object 4 (CD, confidential) to ali"]) :-
    objs([object(1,'Fax',lee,1,0), object(2,'Notes',park,0,0), object(4,'CD',ali,1,1)]),
    findall(P, ( member(I, [1,2,4]), tpb(object_tasks(I, [_, task(_, P)])) ), Ps).
test(object_tasks_unknown_object, [fail]) :-
    objs([object(3,'Mail',kim,0,1)]), tpb(object_tasks(9, _)).
test(object_tasks_unknown_receiver, [fail]) :-
    objs([object(3,'Mail',x9,0,1)]), tpb(object_tasks(3, _)).
test(object_tasks_det, N == 1) :-
    objs([object(3,'Mail',kim,0,1)]), aggregate_all(count, tpb(object_tasks(3, _)), N).

test(task_kinds, Ks == [take, hand]) :-
    findall(K, ( member(N, [1, 2]), task_procedure_base:service_task_kind(deliverObject, N, K) ), Ks).
test(categories, Cs == ['Mail', 'Fax', 'Notes', 'Report', 'Parcel', 'CD']) :-
    findall(C, task_procedure_base:object_category(C), Cs).
test(category_taken, fail) :-
    task_procedure_base:category_refusal('Mail', _).
test(category_typo, T == "unknown category 'Mial': the desk takes Mail, Fax, Notes, Report, Parcel, CD (object_category/1 of the Task-Procedure Base)") :-
    task_procedure_base:category_refusal('Mial', T).

:- end_tests(task_procedure_base).
