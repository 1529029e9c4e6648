%  run_tests.pl -- run the Policy-Base plunit tests.
%
%  From the repository root:
%
%  swipl src/main/prolog/run_tests.pl            # office/, office-scalable/, hospital/, hospital-scalable/, examples/hospital-linen/, examples/office-learns-absence/, carehome/ and loader tests
%  swipl src/main/prolog/run_tests.pl DIR        # only the .plt files of policy DIR
%
%  Each policy directory runs in a swipl process of its own (office/ and
%  hospital/ share module names, e.g. explain_plan), started with the same
%  swipl executable.  In a process: DIR is loaded with
%  kbh_loader:kbh_load_policy_dir/2, then every DIR/*.plt is loaded and
%  run_tests/0 runs them.
%
%  Exit status 0 only if every policy file loaded without error or
%  warning, every .plt loaded cleanly and all tests passed; 1 otherwise.
%  The last line printed is "run_tests: PASSED ..." or "run_tests: FAILED ...".

:- initialization(main, main).

:- prolog_load_context(directory, D), asserta(user:kbh_prolog_dir(D)).
:- use_module(kbh_loader).
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(lists)).
:- use_module(library(apply)).

main :-
    current_prolog_flag(argv, Argv),
    (   Argv = []             -> run_all
    ;   Argv = ['--loader']   -> run_loader_tests
    ;   Argv = [Dir]          -> run_dir(Dir)
    ;   format(user_error, "usage: swipl run_tests.pl [POLICY_DIR]~n", []),
        halt(2)
    ).

%  All: one child process per part; exit 0 iff all children exit 0.
run_all :-
    kbh_prolog_dir(Here),
    directory_file_path(Here, 'office', Office),
    directory_file_path(Here, 'office-scalable', Scalable),
    directory_file_path(Here, 'hospital', Hospital),
    directory_file_path(Here, 'hospital-scalable', HScalable),
    directory_file_path(Here, 'examples/hospital-linen', Linen),
    directory_file_path(Here, 'examples/office-learns-absence', Learns),
    directory_file_path(Here, 'carehome', Care),
    maplist(run_child, [Office, Scalable, Hospital, HScalable, Linen, Learns, Care, '--loader'], Codes),
    pairs_keys_values(Pairs, [office, 'office-scalable', hospital, 'hospital-scalable', 'hospital-linen', 'office-learns-absence', carehome, loader], Codes),
    (   maplist(==(0), Codes)
    ->  format("run_tests: PASSED ~w~n", [Pairs]), halt(0)
    ;   format("run_tests: FAILED ~w~n", [Pairs]), halt(1)
    ).

run_child(Arg, Code) :-
    current_prolog_flag(executable, Exe),
    kbh_prolog_dir(Here),
    directory_file_path(Here, 'run_tests.pl', Script),
    process_create(Exe, [Script, Arg], [process(Pid)]),
    process_wait(Pid, Status),
    (   Status = exit(Code0) -> Code = Code0 ; Code = Status ).

run_dir(Dir0) :-
    absolute_file_name(Dir0, Dir, [file_type(directory), access(read)]),
    kbh_load_policy_dir(Dir, LoadErrors),
    report(Dir, "policy load", LoadErrors),
    directory_files(Dir, Entries),
    include([E]>>file_name_extension(_, plt, E), Entries, Plts0),
    msort(Plts0, Plts),
    maplist([E,F]>>directory_file_path(Dir, E, F), Plts, Files),
    load_plts(Dir, Files, PltErrors),
    run_and_exit(Dir, LoadErrors, PltErrors, Files).

run_loader_tests :-
    kbh_prolog_dir(Here),
    directory_file_path(Here, 'kbh_loader.plt', Plt),
    load_plts(Here, [Plt], PltErrors),
    run_and_exit(loader, [], PltErrors, [Plt]).

load_plts(Dir, Files, Errors) :-
    kbh_collect_messages(load_files(user:Files, [if(changed)]), Errors),
    report(Dir, "test load", Errors).

run_and_exit(What, LoadErrors, PltErrors, Files) :-
    (   Files == []
    ->  format("run_tests: ~w: no .plt files~n", [What]), Ok0 = false
    ;   Ok0 = true
    ),
    (   run_tests -> Passed = true ; Passed = false ),
    (   Ok0 == true, Passed == true, LoadErrors == [], PltErrors == []
    ->  format("run_tests: ~w: PASSED~n", [What]), halt(0)
    ;   length(LoadErrors, NL), length(PltErrors, NP),
        format("run_tests: ~w: FAILED (tests passed: ~w, policy load errors: ~w, test load errors: ~w)~n",
               [What, Passed, NL, NP]),
        halt(1)
    ).

report(_, _, []) :- !.
report(Dir, What, Errors) :-
    format(user_error, "run_tests: ~w errors in ~w:~n", [What, Dir]),
    forall(member(E, Errors), format(user_error, "  ~w~n", [E])).
