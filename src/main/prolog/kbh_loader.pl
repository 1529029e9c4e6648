/*  kbh_loader.pl -- load a Policy-Base directory (XSB .P modules) into
    SWI-Prolog and report every load error and warning.

    Not a policy: plain SWI-Prolog module used by the KB Planner (through
    JPL) and by run_tests.pl.

    Usage:
        ?- use_module('src/main/prolog/kbh_loader').
        ?- kbh_load_policy_dir('src/main/prolog/office', Errors).
        Errors = [].

    Each Foo.P file becomes module `Foo` (SWI-Prolog's XSB dialect names
    the module after the file).  Loading a second directory into the same
    process works only if its module names do not clash with those already
    loaded (office/ and hospital/ both have explain_plan.P and kbh_lists.P,
    so load one scenario per process; run_tests.pl starts one swipl per
    directory).  Loading the same directory twice is harmless (files already
    loaded are not reloaded unless changed).
*/
:- module(kbh_loader,
          [ kbh_load_policy_dir/2,      % +Dir, -Errors
            kbh_policy_files/2,         % +Dir, -AbsFiles
            kbh_collect_messages/2,     % :Goal, -Errors
            kbh_set_directive_time_limit/1, % +Seconds
            kbh_load_guarded/3,         % +Files, +If, -Errors
            kbh_undefined_calls/2       % +Dir, -Errors
          ]).
:- meta_predicate kbh_collect_messages(0, -).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(time)).

:- dynamic collecting/1, collected/2.   % collecting(Id), collected(Id, String)

%  A policy file's own goals (:- Goal. that is not a declaration) run
%  guarded, with the file and line: an exception or a failure is reported,
%  output is kept off the caller's stdout (a --json run), halt is refused
%  (a Policy-Base must not end KBH), and a goal that runs past the
%  directive time limit is stopped.  The goals are recorded while the
%  files load and run, in load order, once load_files/2 has returned:
%  SWI-Prolog 9 delivers no signal while load_files/2 runs a directive
%  (not even one of initialization/1), so neither call_with_time_limit/2's
%  alarm nor SIGTERM would stop a loop there.  Declarations (export,
%  dynamic, op, ...) still run at once.  So a Policy-Base's goal sees every
%  file loaded, but no load context (prolog_load_context/2 fails in it).

:- dynamic loading_policy/1.       % loading_policy(Id): a Policy-Base is loading
:- dynamic pending_directive/4.     % pending_directive(Id, M:Goal, File, Line)
:- dynamic halt_refused/0.          % the running goal's halt was refused
:- dynamic running_directive/2.     % running_directive(File, Line): the goal now running
:- dynamic directive_time_limit/1.  % seconds; set by the KB Planner
directive_time_limit(2).

%! kbh_set_directive_time_limit(+Seconds) is det.
%  The limit on each of a Policy-Base's own goals while it loads.
kbh_set_directive_time_limit(Seconds) :-
    must_be(positive_integer_or_float, Seconds),
    retractall(directive_time_limit(_)),
    assertz(directive_time_limit(Seconds)).

error:has_type(positive_integer_or_float, X) :- number(X), X > 0.

:- multifile user:term_expansion/2.
:- dynamic user:term_expansion/2.
user:term_expansion((:- Goal), (:- kbh_loader:defer_directive(Id, M:Goal, File, Line))) :-
    loading_policy(Id),
    nonvar(Goal),
    \+ declaration(Goal),
    prolog_load_context(module, M),
    source_location(File, Line).

declaration(Goal) :-
    functor(Goal, Name, _),
    memberchk(Name, [export, import, dynamic, table, module, use_module, ensure_loaded, op,
                     discontiguous, multifile, index, mode, hilog, local, thread_shared,
                     thread_private, compiler_options, document_export, document_import,
                     ldoption, initialization, set_prolog_flag, style_check, meta_predicate,
                     % these shape what the rest of the file compiles to (plunit's units, ...)
                     begin_tests, end_tests, include, reexport, expects_dialect, encoding,
                     license, public, non_terminal, det, create_prolog_flag]).

defer_directive(Id, Goal, File, Line) :-
    assertz(pending_directive(Id, Goal, File, Line)).

%  Runs the goals recorded under Id, each once, in load order.
run_deferred_directives(Id) :-
    forall(retract(pending_directive(Id, Goal, File, Line)),
           setup_call_cleanup(asserta(running_directive(File, Line)),
                              guarded_directive(Goal, File, Line),
                              ( retractall(running_directive(_, _)), retractall(halt_refused) ))).

guarded_directive(Goal, File, Line) :-
    directive_time_limit(Limit),
    catch(with_output_to(string(Out),
                         (call_with_time_limit(Limit, Goal) -> Ok = true ; Ok = false)),
          E, true),
    (   nonvar(E)
    ->  directive_error(E, Why), note(File, Line, error, Why)
    ;   Ok == false, \+ retract(halt_refused)
    ->  note(File, Line, warning, "the directive failed")
    ;   true
    ),
    (   nonvar(Out), Out \== ""
    ->  split_string(Out, "", "\n ", [Shown]),
        format(string(W), "the directive printed ~q; a Policy-Base's output is not shown", [Shown]),
        note(File, Line, warning, W)
    ;   true
    ).

directive_error(unwind(halt(_)), "the directive called halt; a Policy-Base may not end KBH") :- !.
directive_error(time_limit_exceeded, Why) :- !,
    directive_time_limit(Limit),
    format(string(Why), "the directive ran past the time limit of ~w s and was stopped", [Limit]).
directive_error(E, Why) :-
    (   catch('$messages':translate_message(E, Lines, []), _, fail),
        Lines \= [],
        \+ ( Lines = [Fmt-_|_], atomic(Fmt), sub_atom(Fmt, _, _, _, 'Unknown') )
    ->  with_output_to(string(T), print_message_lines(current_output, '', Lines)),
        split_string(T, "", "\n ", [Why0]),
        format(string(Why), "the directive raised: ~w", [Why0])
    ;   format(string(Why), "the directive raised ~q", [E])
    ).

note(File, Line, Kind, Why) :-
    collecting(Id), !,
    format(string(S), "~w:~w: ~w: ~w", [File, Line, Kind, Why]),
    assertz(collected(Id, S)).
note(_, _, _, _).

%  halt/0 called from a policy goal deeper down: cancelled while loading.
:- at_halt(kbh_loader:refuse_halt_while_loading).
refuse_halt_while_loading :-
    collecting(Id), !,
    (   ( running_directive(File, Line) -> true ; source_location(File, Line) )
    ->  format(string(S), "~w:~w: error: a directive called halt; a Policy-Base may not end KBH", [File, Line])
    ;   S = "error: a directive called halt; a Policy-Base may not end KBH"
    ),
    assertz(collected(Id, S)),
    assertz(halt_refused),
    cancel_halt('a Policy-Base may not end KBH').
refuse_halt_while_loading.

%! kbh_policy_files(+Dir, -AbsFiles) is det.
%  Absolute paths of the .P files of Dir, sorted by name.
kbh_policy_files(Dir, Files) :-
    must_be(atom, Dir),
    absolute_file_name(Dir, AbsDir, [file_type(directory), access(read)]),
    directory_files(AbsDir, Entries),
    include([E]>>file_name_extension(_, 'P', E), Entries, PFiles0),
    msort(PFiles0, PFiles),
    maplist([E,F]>>directory_file_path(AbsDir, E, F), PFiles, Files).

%! kbh_load_policy_dir(+Dir, -Errors) is det.
%  Loads every .P file of Dir under the XSB dialect, all in one
%  load_files/2 call (imports between the modules load the imported file
%  first, from the importing file's own directory, so no dependency order
%  is needed).  Errors is the list of error and warning messages raised
%  while loading, each a string "File:Line: Kind: message" (File:Line of
%  the clause being loaded when the position is not known otherwise);
%  [] when all is clean.  The messages are not printed.
kbh_load_policy_dir(Dir, Errors) :-
    kbh_policy_files(Dir, Files),
    (   Files == []
    ->  format(string(E), "~w: no .P policy files in this directory", [Dir]),
        Errors = [E]
    ;   kbh_load_guarded(Files, changed, Errors)
    ).

%! kbh_load_guarded(+Files, +If, -Errors) is det.
%  Loads Files as a Policy-Base (load_files/2 option if(If)), their own
%  goals recorded while loading and run guarded afterwards (see above).
kbh_load_guarded(Files, If, Errors) :-
    gensym(kbh_policy_, Id),
    setup_call_cleanup(
        asserta(loading_policy(Id)),
        kbh_collect_messages(
            ( load_files(Files, [dialect(xsb), imports([]), if(If)]),
              retractall(loading_policy(Id)),
              run_deferred_directives(Id) ),
            Errors),
        ( retractall(loading_policy(Id)), retractall(pending_directive(Id, _, _, _)) )).

%! kbh_undefined_calls(+Dir, -Errors) is det.
%  Errors names each clause of the loaded Policy-Base of Dir that calls a
%  predicate no module defines, with the clause's file and line, as
%  "File:Line: error: ..." (a plan would otherwise stop with "unknown
%  procedure", naming neither).  Walking the code costs about 0.1 s, so
%  the KB Planner asks only when such a call has happened, and kbh doctor
%  always.
kbh_undefined_calls(Dir, Errors) :-
    kbh_policy_files(Dir, Files),
    findall(M, ( member(F, Files), module_property(M, file(F)) ), Ms0),
    sort(Ms0, Ms),
    use_module(library(prolog_codewalk)),
    kbh_collect_messages(
        (   Ms == []
        ->  true
        ;   prolog_walk_code([undefined(trace), modules(Ms), on_trace(kbh_loader:undefined_call),
                              source(false), infer_meta_predicates(false)])
        ),
        Errors).

:- public undefined_call/3.
undefined_call(Callee, Caller, Where) :-
    strip_module(Callee, CM, CG), functor(CG, CN, CA),
    strip_module(Caller, _, RG), functor(RG, RN, RA),
    (   clause_ref(Where, Ref),
        clause_property(Ref, file(File)), clause_property(Ref, line_count(Line))
    ->  true
    ;   File = '?', Line = 0
    ),
    format(string(Why), "~w/~w calls ~w:~w/~w, which no module of the Policy-Base defines or imports",
           [RN, RA, CM, CN, CA]),
    note(File, Line, error, Why).

clause_ref(clause_term_position(Ref, _), Ref).
clause_ref(clause(Ref), Ref).

%! kbh_collect_messages(:Goal, -Errors) is det.
%  Runs Goal once; Errors are the error and warning messages printed
%  meanwhile (not printed), as strings "File:Line: Kind: message", plus
%  an exception Goal raised, or a line saying it failed.
kbh_collect_messages(Goal, Errors) :-
    gensym(kbh_load_, Id),
    setup_call_cleanup(
        asserta(collecting(Id)),
        catch(( call(Goal) -> true
              ; format(string(F), "goal failed: ~q", [Goal]),
                assertz(collected(Id, F)) ),
              Ex, record_exception(Id, Ex)),
        retractall(collecting(Id))),
    findall(S, retract(collected(Id, S)), Errors).

record_exception(Id, Ex) :-
    message_to_codes_(Ex, S),
    assertz(collected(Id, S)).

:- multifile user:message_hook/3.
user:message_hook(Term, Kind, Lines) :-
    memberchk(Kind, [error, warning]),
    collecting(Id), !,
    message_location(Term, Loc),
    with_output_to(string(Msg), print_message_lines(current_output, '', Lines)),
    split_string(Msg, "", "\n ", [Msg1]),
    format(string(S), "~w~w: ~w", [Loc, Kind, Msg1]),
    assertz(collected(Id, S)).

message_location(Term, Loc) :-
    (   Term = undefined_export(M, Name/Arity), module_property(M, file(File))
    ->  export_line(File, Name/Arity, Line)     % the module's file, not the one loading when it is checked
    ;   sub_term(file(File, Line, _, _), Term), atomic(File), integer(Line)
    ->  true
    ;   sub_term(stream(_, Line, _, _), Term), integer(Line),
        source_location(File, _)
    ->  true
    ;   source_location(File, Line)
    ->  true
    ;   prolog_load_context(file, File), File = File, Line = '?'
    ->  true
    ;   File = none
    ),
    (   File == none
    ->  Loc = ""
    ;   format(string(Loc), "~w:~w: ", [File, Line])
    ).

%  The first line of File that names Name/Arity (its export list), else 1.
export_line(File, Name/Arity, Line) :-
    format(string(PI), "~w/~w", [Name, Arity]),
    catch(read_file_to_string(File, Text, []), _, Text = ""),
    split_string(Text, "\n", "", Lines),
    (   nth1(Line, Lines, L), sub_string(L, _, _, _, PI)
    ->  true
    ;   Line = 1
    ).

message_to_codes_(Ex, S) :-
    message_to_codes(Ex, _, Codes), !,
    string_codes(S0, Codes),
    format(string(S), "error: ~w", [S0]).
message_to_codes_(Ex, S) :-
    format(string(S), "error: ~q", [Ex]).

message_to_codes(Term, Kind, Codes) :-
    Kind = error,
    '$messages':translate_message(Term, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).
