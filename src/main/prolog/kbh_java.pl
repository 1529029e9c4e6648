/*  kbh_java.pl -- what the Java KB Planner asks of Prolog besides the policies.

    Not a policy module: this file holds the plumbing the KBPlanner needs to
    read a user's facts file, swap the dynamic EDB, and start a Policy-Base
    afresh.  The policies themselves stay in the XSB
    modules under office/ and hospital/.
*/
:- module(kbh_java,
          [ kbh_read_terms/3,       % +File, -Terms, -Errors
            kbh_replace_facts/3,    % +Module, +Name/Arity, +Facts
            kbh_with_facts/4,       % +Module, +Name/Arity, +Facts, :Goal
            kbh_facts_text/3,       % +Module, +Name/Arity, -Texts
            kbh_fact_text/5,        % +Text, +Name/Arity, -Canonical, -Key, -Error
            kbh_replace_facts_text/3, % +Module, +Name/Arity, +Texts
            kbh_reload_dir/2,       % +Dir, -Errors
            kbh_requests/4,         % +Key, +Drop, +Add, -Requests
            kbh_call_with_time_limit/2 % +Seconds, :Goal
          ]).

%!  kbh_read_terms(+File, -Terms, -Errors) is det.
%
%   Reads every clause of File, skipping directives such as `:- export`.
%   Terms is a list of Term-Line, Line the line where the clause starts.
%   Errors is a list of strings "File:Line: message", one for each clause
%   that does not parse; reading goes on after a bad clause.
kbh_read_terms(File, Terms, Errors) :-
    setup_call_cleanup(open(File, read, S),
                       read_all(S, File, Terms, Errors),
                       close(S)).

% A facts file in the thesis's XSB module form (:- export object/5.) reads
% with XSB's operators, as the Policy-Base's own files are loaded; these
% stay local to this module.
:- op(1050, fy, import).
:- op(1050, fx, export).
:- op(1040, xfx, from).

read_all(S, File, Terms, Errors) :-
    stream_property(S, position(Before)),
    catch(read_term(S, T, [syntax_errors(error), term_position(P), module(kbh_java)]), E, true),
    (   nonvar(E)
    ->  error_text(File, E, Msg),
        Errors = [Msg|Es],
        stream_property(S, position(After)),
        (   After == Before
        ->  Terms = [], Es = []                 % no progress: stop here
        ;   read_all(S, File, Terms, Es)
        )
    ;   T == end_of_file
    ->  Terms = [], Errors = []
    ;   T = (:- _)
    ->  read_all(S, File, Terms, Errors)
    ;   stream_position_data(line_count, P, Line),
        too_big(T, Why)
    ->  format(string(Msg), "~w:~w: ~w", [File, Line, Why]),
        Errors = [Msg|Es],
        read_all(S, File, Terms, Es)
    ;   stream_position_data(line_count, P, Line),
        Terms = [T-Line|Ts],
        read_all(S, File, Ts, Errors)
    ).

%   Limits on a fact read from a file or sent to a server, checked here before JPL turns it into
%   Java: JPL converts a term recursively, and a term nested about 1,800
%   deep overflows the C stack and kills the JVM (a list of 200,000 elements
%   overflows Java's stack).  A fact of persons, rooms or objects needs a
%   few levels and short lists.
max_term_depth(64).
max_list_length(10000).
max_term_cells(200000).

too_big(T, Why) :-
    term_size(T, Cells), max_term_cells(Max), Cells > Max, !,
    format(string(Why), "a clause of ~D cells: at most ~D are read from a facts file", [Cells, Max]).
too_big(T, Why) :-
    max_term_depth(Max), \+ within_depth(T, Max), !,
    format(string(Why), "a term nested more than ~w levels deep: a fact here needs a few", [Max]).
too_big(T, Why) :-
    max_list_length(Max), long_list(T, Max, N), !,
    format(string(Why), "a list of ~D elements: at most ~D are read from a facts file", [N, Max]).

within_depth(T, _) :- \+ compound(T), !.
within_depth(_, 0) :- !, fail.
within_depth(T, D) :-
    D1 is D - 1,
    (   is_list(T) -> forall(member(X, T), within_depth(X, D1))
    ;   forall(arg(_, T, A), within_depth(A, D1))
    ).

long_list(T, Max, N) :- is_list(T), length(T, N), N > Max, !.
long_list(T, Max, N) :-
    compound(T),
    (   is_list(T) -> member(X, T) ; arg(_, T, X) ),
    long_list(X, Max, N), !.

error_text(File, error(syntax_error(What), stream(_, Line, _, _)), Msg) :- !,
    format(string(Msg), "~w:~w: syntax error: ~w", [File, Line, What]).
error_text(File, error(syntax_error(What), file(_, Line, _, _)), Msg) :- !,
    format(string(Msg), "~w:~w: syntax error: ~w", [File, Line, What]).
error_text(File, E, Msg) :-
    message_to_codes(E, Codes),
    format(string(Msg), "~w: ~s", [File, Codes]).

message_to_codes(E, Codes) :-
    catch(message_to_codes_(E, Codes), _, format(codes(Codes), "~q", [E])).
message_to_codes_(E, Codes) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

%!  kbh_replace_facts(+Module, +NameArity, +Facts:list) is det.
%
%   Replaces the dynamic EDB predicate Module:Name/Arity by Facts, in order.
kbh_replace_facts(Module, Name/Arity, Facts) :-
    functor(Head, Name, Arity),
    retractall(Module:Head),
    forall(member(F, Facts), assertz(Module:F)).

%!  kbh_with_facts(+Module, +NameArity, +Facts:list, :Goal) is semidet.
%
%   Asks Goal (once) with Module:Name/Arity being Facts, and puts back
%   the facts it had before, whatever Goal does (succeeds, fails, raises,
%   or is stopped at its time limit): the facts of one question travel
%   with the question, and the EDB is not left as the last question had it.
kbh_with_facts(Module, NameArity, Facts, Goal) :-
    kbh_edb:with_facts(Module:NameArity, Facts, Goal).

%!  kbh_facts_text(+Module, +NameArity, -Texts:list(string)) is det.
%
%   The facts of Module:Name/Arity, each written as Prolog reads it back
%   (quoted), in order: what a server keeps of them in its database.
kbh_facts_text(Module, Name/Arity, Texts) :-
    functor(Head, Name, Arity),
    findall(T, ( clause(Module:Head, true), format(string(T), "~q", [Head]) ), Texts).

%!  kbh_fact_text(+Text, +NameArity, -Canonical, -Key, -Error) is det.
%
%   Reads one fact of Name/Arity from Text.  On success Error is "" and
%   Canonical is the fact written back, Key its first argument as text;
%   otherwise Error says what is wrong (a syntax error, another predicate,
%   a variable, a rule).
kbh_fact_text(Text, NameArity, Canonical, Key, Error) :-
    (   catch(fact_text(Text, NameArity, Canonical0, Key0, Error0), _, fail)
    ->  Canonical = Canonical0, Key = Key0, Error = Error0
    ;   Canonical = "", Key = "", Error = "it cannot be read as a fact"   % det for the Java side, whatever the text
    ).

fact_text(Text, Name/Arity, Canonical, Key, Error) :-
    catch(one_term(Text, T, More), E, true),
    (   nonvar(E) -> fact_error_text(E, Error), Canonical = "", Key = ""
    ;   T == end_of_file -> Error = "no fact in it", Canonical = "", Key = ""
    ;   too_big(T, Why) -> Error = Why, Canonical = "", Key = ""
    ;   More \== end_of_file -> Error = "more than one clause", Canonical = "", Key = ""
    ;   T = (_ :- _) -> Error = "a rule, not a fact", Canonical = "", Key = ""
    ;   \+ ground(T) -> Error = "a fact with a variable in it", Canonical = "", Key = ""
    ;   \+ functor(T, Name, Arity) ->
        format(string(Error), "not a ~w/~w fact", [Name, Arity]), Canonical = "", Key = ""
    ;   Error = "", format(string(Canonical), "~q", [T]),
        arg(1, T, K), format(string(Key), "~w", [K])
    ).

%   The first term of Text (a final '.' optional) and what follows it.
one_term(Text0, T, More) :-
    split_string(Text0, "", " \t\r\n", [Trim]),
    (   sub_string(Trim, _, 1, 0, ".") -> Text = Trim ; string_concat(Trim, " .", Text) ),
    setup_call_cleanup(open_string(Text, S),
                       ( read_term(S, T, [syntax_errors(error)]),
                         read_term(S, More, [syntax_errors(error)]) ),
                       close(S)).

fact_error_text(E, Text) :-
    (   E = error(syntax_error(What), _) -> format(string(Text), "syntax error: ~w", [What])
    ;   format(string(Text), "~q", [E])
    ).

%!  kbh_replace_facts_text(+Module, +NameArity, +Texts) is det.
%
%   kbh_replace_facts/3 with each fact given as text (checked before).
kbh_replace_facts_text(Module, NameArity, Texts) :-
    findall(T, ( member(X, Texts), term_string(T, X) ), Facts),
    kbh_replace_facts(Module, NameArity, Facts).

%!  kbh_reload_dir(+Dir, -Errors) is det.
%
%   Loads the Policy-Base of Dir again, as on a fresh start: the dynamic
%   EDB goes back to what the facts files say (a reload alone would keep
%   the facts asserted at run time), then every file is consulted again.
%   Errors as for kbh_loader:kbh_load_policy_dir/2.
kbh_reload_dir(Dir, Errors) :-
    kbh_loader:kbh_policy_files(Dir, Files),       % an overlay's and its bases'
    forall(( member(F, Files), source_file(M:H, F), predicate_property(M:H, dynamic) ),
           retractall(M:H)),
    kbh_loader:kbh_load_guarded(Files, true, Errors).

%!  kbh_call_with_time_limit(+Seconds, :Goal) is semidet.
%
%   call_with_time_limit/2 for the KB Planner's queries: Goal is run as by
%   once/1, and when it runs past Seconds it is stopped with the exception
%   time_limit_exceeded (at once when Seconds =< 0).  Nested calls keep the
%   earliest deadline.
%
%   Why not call_with_time_limit/2 itself: its alarm is installed and removed
%   on every call, and each time it wakes library(time)'s scheduler thread.
%   Measured through JPL on Debian's 9.0.4, one query after another from
%   Java (the Prolog thread waits between them), that costs about 20-25 us a
%   query, more than all the rest of a small query's cost in JPL.  Here a
%   query only writes its deadline into a global flag (about 1 us); one
%   watchdog thread, started on first use, reads the flag at least every
%   50 ms (or at the deadline, if sooner) and, once the deadline has passed,
%   signals the thread that set it.  The signal's goal checks the deadline
%   again in that thread, so a signal that arrives after the query ended, or
%   in another query, does nothing.  A goal is therefore stopped at most
%   about 50 ms after its limit (when its query started while the watchdog
%   was sleeping), never before.  For one Prolog thread, as the KB Planner
%   runs every query on one thread (PrologEngine).
:- use_module(lib/kbh_edb).
:- meta_predicate kbh_call_with_time_limit(+, 0).
:- meta_predicate kbh_with_facts(+, +, +, 0).

%!  kbh_requests(+Key, +Drop, +Add, -Requests) is det.
%
%   The request list a setting-contract question carries, kept on this
%   side between questions so that a thousand request terms do not cross
%   JPL for every question when one request came or went: Requests is the
%   list last kept under Key less the requests whose ids are in Drop, then
%   Add; Drop = all keeps Add alone.  Java's RequestMirror says what
%   changed.  Mechanism, not knowledge: the contract's predicates still
%   get their requests as an argument.
:- dynamic kept_requests/2.

kbh_requests(Key, all, Add, Add) :- !,
    retractall(kept_requests(Key, _)),
    assertz(kept_requests(Key, Add)).
kbh_requests(Key, [], [], Requests) :- !,
    kept_requests(Key, Requests).
kbh_requests(Key, Drop, Add, Requests) :-
    kept_requests(Key, Old),
    list_to_ord_set(Drop, Gone),
    exclude(gone_(Gone), Old, Kept),
    append(Kept, Add, Requests),
    retractall(kept_requests(Key, _)),
    assertz(kept_requests(Key, Requests)).

gone_(Gone, Request) :- arg(1, Request, Id), ord_memberchk(Id, Gone).

kbh_call_with_time_limit(Seconds, Goal) :-
    Seconds > 0,
    !,
    kbh_time_limit_watchdog,
    get_time(Now),
    Deadline0 is Now + Seconds,
    flag(kbh_time_limit_deadline, Outer, Outer),
    (   Outer > 0, Outer < Deadline0 -> Deadline = Outer ; Deadline = Deadline0 ),
    setup_call_cleanup(flag(kbh_time_limit_deadline, _, Deadline),
                       once(Goal),
                       flag(kbh_time_limit_deadline, _, Outer)).
kbh_call_with_time_limit(_, _) :-
    throw(time_limit_exceeded).

kbh_time_limit_watchdog :-
    flag(kbh_time_limit_watchdog, W, W),
    W =:= 1,
    !.
kbh_time_limit_watchdog :-
    thread_self(Me),
    thread_create(time_limit_watchdog(Me, 0), _, [alias(kbh_time_limit_watchdog), detached(true)]),
    flag(kbh_time_limit_watchdog, _, 1).

%   time_limit_watchdog(+Thread, +Signalled): Signalled is the last deadline
%   signalled, so that one deadline is signalled once.
time_limit_watchdog(Thread, Signalled) :-
    flag(kbh_time_limit_deadline, Deadline, Deadline),
    get_time(Now),
    (   Deadline > 0, Now >= Deadline, Deadline =\= Signalled
    ->  catch(thread_signal(Thread, kbh_java:time_limit_passed), _, true),
        Next = Deadline,
        Wait = 0.05
    ;   Deadline > 0, Now < Deadline
    ->  Next = Signalled,
        Wait is min(0.05, Deadline - Now)
    ;   Next = Signalled,
        Wait = 0.05
    ),
    sleep(Wait),
    time_limit_watchdog(Thread, Next).

%   Run by the watched thread when signalled: throws only when its own
%   current deadline has passed.
time_limit_passed :-
    flag(kbh_time_limit_deadline, Deadline, Deadline),
    get_time(Now),
    (   Deadline > 0, Now >= Deadline
    ->  throw(time_limit_exceeded)
    ;   true
    ).
