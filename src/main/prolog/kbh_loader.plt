% plunit tests for kbh_loader.pl.  Run in a process of their own
% (run_tests.pl does): they load a broken copy of office/senior.P whose
% module names would clash with an already loaded office/ directory.
:- begin_tests(kbh_loader, [setup(make_broken_dir), cleanup(remove_broken_dir)]).

:- dynamic here/1, broken_dir/1.
:- prolog_load_context(directory, D), retractall(here(_)), assertz(here(D)).

make_broken_dir :-
    here(Here),
    tmp_file(kbh_broken, Tmp), make_directory(Tmp),
    retractall(broken_dir(_)), assertz(broken_dir(Tmp)),
    directory_file_path(Here, 'office/person_facts.P', PF),
    directory_file_path(Tmp, 'person_facts.P', PF2), copy_file(PF, PF2),
    directory_file_path(Here, 'office/senior.P', SF),
    read_file_to_string(SF, S0, []),
    % break it: a stray comma in a head, and a lost final period
    once(sub_string(S0, B1, _, A1, "rank(SId, 4) :-")),
    sub_string(S0, 0, B1, _, Pre), sub_string(S0, _, A1, 0, Post),
    string_concat(Pre, "rank(SId, 4) :- ,", P1), string_concat(P1, Post, S1),
    once(sub_string(S1, B2, _, A2, "SrSId = SId1.\n    % First")),
    sub_string(S1, 0, B2, _, Pre2), sub_string(S1, _, A2, 0, Post2),
    atomic_list_concat([Pre2, "SrSId = SId1\n    % First", Post2], S2),
    directory_file_path(Tmp, 'senior.P', SF2),
    setup_call_cleanup(open(SF2, write, Out), write(Out, S2), close(Out)).

remove_broken_dir :-
    broken_dir(Tmp), delete_directory_and_contents(Tmp).

test(broken_copy_reports_file_and_line, true(Found == true)) :-
    broken_dir(Tmp),
    kbh_load_policy_dir(Tmp, Errors),
    Errors \== [],
    (   member(E, Errors), sub_string(E, _, _, _, "senior.P:15:"),
        sub_string(E, _, _, _, "Syntax error")
    ->  Found = true
    ;   Found = Errors
    ).
test(every_error_names_a_file, Bad == []) :-
    broken_dir(Tmp),
    kbh_load_policy_dir(Tmp, Errors),     % reload: files unchanged, no errors again
    exclude([E]>>sub_string(E, _, _, _, ".P:"), Errors, Bad).
test(clean_dir_no_errors, Errors == []) :-
    here(Here), directory_file_path(Here, hospital, Dir),
    kbh_load_policy_dir(Dir, Errors).
% the default facts are the 5.3.2 sample; its request 2 (patient p02's
% deliverMedicine) is refused by may_request/2, see PORTING.md
test(clean_dir_is_usable, L == [101,110,1001,110,110,101]) :-
    service_plan:service_plan(L).
test(empty_dir, [true(sub_string(E, _, _, _, "no .P policy files"))]) :-
    tmp_file(kbh_empty, Tmp), make_directory(Tmp),
    kbh_load_policy_dir(Tmp, [E]),
    delete_directory(Tmp).
test(missing_dir, [throws(error(existence_error(_, _), _))]) :-
    kbh_load_policy_dir('/nonexistent/kbh/policy', _).

:- end_tests(kbh_loader).

% Overlays: a folder naming its base in kbh_folder.P.  Each test makes its
% folders in a temporary directory; the ones that load a Policy-Base run in
% their own process (run_tests.pl --loader), after the tests above.
:- begin_tests(kbh_overlays).

:- dynamic here/1.
:- prolog_load_context(directory, D), retractall(here(_)), assertz(here(D)).

tmp_dir(Prefix, Dir) :- tmp_file(Prefix, Dir), make_directory(Dir).

write_file(Dir, Name, Text) :-
    directory_file_path(Dir, Name, F),
    setup_call_cleanup(open(F, write, Out), write(Out, Text), close(Out)).

test(overlay_takes_the_base_modules_it_does_not_replace, [true(Own-Base == overlay-hospital)]) :-
    here(Here), directory_file_path(Here, hospital, Hospital),
    tmp_dir(kbh_overlay, Tmp),
    format(string(K), "base('~w').~n", [Hospital]), write_file(Tmp, 'kbh_folder.P', K),
    directory_file_path(Hospital, 'location_facts.P', LF), directory_file_path(Tmp, 'location_facts.P', LF2),
    copy_file(LF, LF2),
    kbh_policy_files(Tmp, Files),
    maplist([F, D]>>( file_directory_name(F, D0), ( D0 == Tmp -> D = overlay ; D = hospital ) ), Files, Ds),
    msort(Ds, Sorted), Sorted = [Base|_], last(Sorted, Own),
    kbh_policy_file(Tmp, 'location_facts.P', Mine), file_directory_name(Mine, Tmp),
    kbh_replaced_modules(Tmp, Hospital, Replaced), Replaced == [location_facts],
    delete_directory_and_contents(Tmp).
test(chain_of_overlays, [true(Chain == [C, B, Hospital])]) :-
    here(Here), directory_file_path(Here, hospital, Hospital),
    tmp_dir(kbh_chain, Tmp),
    directory_file_path(Tmp, b, B), make_directory(B),
    directory_file_path(Tmp, c, C), make_directory(C),
    format(string(KB), "base('~w').~n", [Hospital]), write_file(B, 'kbh_folder.P', KB),
    write_file(C, 'kbh_folder.P', "% the folder beside this one\nbase('../b')."),
    kbh_policy_chain(C, Chain, []),
    delete_directory_and_contents(Tmp).
test(missing_base_names_file_and_line, [true(sub_string(E, _, _, _, "kbh_folder.P:2: error: base('../nowhere') is no folder"))]) :-
    tmp_dir(kbh_nobase, Tmp),
    write_file(Tmp, 'kbh_folder.P', "% a typo\nbase('../nowhere')."),
    kbh_load_policy_dir(Tmp, [E]),
    delete_directory_and_contents(Tmp).
test(cycle_of_overlays_is_an_error, [true(sub_string(E, _, _, _, "makes a cycle of overlays"))]) :-
    tmp_dir(kbh_cycle, Tmp),
    directory_file_path(Tmp, a, A), make_directory(A),
    directory_file_path(Tmp, b, B), make_directory(B),
    write_file(A, 'kbh_folder.P', "base('../b')."),
    write_file(B, 'kbh_folder.P', "base('../a')."),
    kbh_load_policy_dir(A, [E]),
    delete_directory_and_contents(Tmp).
test(other_facts_are_refused, [true(sub_string(E, _, _, _, "holds one fact, base('FOLDER')"))]) :-
    tmp_dir(kbh_twofacts, Tmp),
    write_file(Tmp, 'kbh_folder.P', "base('..').\nbase('.')."),
    kbh_load_policy_dir(Tmp, [E]),
    delete_directory_and_contents(Tmp).

:- end_tests(kbh_overlays).
