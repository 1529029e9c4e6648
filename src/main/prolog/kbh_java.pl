/*  kbh_java.pl -- what the Java KB Planner asks of Prolog besides the policies.

    Not a policy module: this file holds the plumbing the KBPlanner needs to
    read a user's facts file, swap the dynamic EDB, and start a Policy-Base
    afresh.  The policies themselves stay in the XSB
    modules under office/ and hospital/.
*/
:- module(kbh_java,
          [ kbh_read_terms/3,       % +File, -Terms, -Errors
            kbh_replace_facts/3,    % +Module, +Name/Arity, +Facts
            kbh_reload_dir/2        % +Dir, -Errors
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

read_all(S, File, Terms, Errors) :-
    stream_property(S, position(Before)),
    catch(read_term(S, T, [syntax_errors(error), term_position(P)]), E, true),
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
        Terms = [T-Line|Ts],
        read_all(S, File, Ts, Errors)
    ).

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

%!  kbh_reload_dir(+Dir, -Errors) is det.
%
%   Loads the Policy-Base of Dir again, as on a fresh start: the dynamic
%   EDB goes back to what the facts files say (a reload alone would keep
%   the facts asserted at run time), then every file is consulted again.
%   Errors as for kbh_loader:kbh_load_policy_dir/2.
kbh_reload_dir(Dir, Errors) :-
    atom_concat(Dir, '/', Prefix),
    forall(( source_file(F), atom_concat(Prefix, _, F),
             source_file(M:H, F), predicate_property(M:H, dynamic) ),
           retractall(M:H)),
    kbh_loader:kbh_policy_files(Dir, Files),
    kbh_loader:kbh_collect_messages(
        load_files(Files, [dialect(xsb), imports([]), if(true)]), Errors).
