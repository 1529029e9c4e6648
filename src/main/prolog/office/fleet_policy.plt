% plunit tests for fleet_policy.P: which robot of the office's fleet carries which object, and the words.
:- begin_tests(fleet_policy).

% The bundled persons: ali 8406, kim and lee 8408, park and smith 8410.
objects([request(1, deliverObject, secretary, kim, none, none, item('Mail', false, false)),
         request(2, deliverObject, secretary, lee, none, none, item('Letter', true, false)),
         request(3, deliverObject, secretary, park, none, none, item('Report', false, false)),
         request(4, deliverObject, secretary, smith, none, none, item('Fax', false, true))]).

travel([travel(secretaryDesk, '8406', 10), travel(secretaryDesk, '8408', 16), travel(secretaryDesk, '8410', 22)]).

both_ready([robot(r1, ready, at(secretaryDesk, 0), []), robot(r2, ready, at(secretaryDesk, 0), [])]).

decisions(Robots, Ds) :-
    objects(Os), travel(T),
    fleet_policy:assignment(Os, Robots, T, Ds).

test(confidential_mail_goes_to_the_locked_drawer, R == r1) :-
    both_ready(Bs), decisions(Bs, Ds),
    memberchk(decide(2, R, _, _), Ds).

test(one_robot_to_a_room, R1 == R2) :-
    % kim and lee share Room 8408: their objects go on one robot (lee's confidential letter takes it to r1).
    both_ready(Bs), decisions(Bs, Ds),
    memberchk(decide(1, R1, _, _), Ds), memberchk(decide(2, R2, _, _), Ds).

test(the_other_room_to_the_robot_that_carries_fewer, R == r2) :-
    both_ready(Bs), decisions(Bs, Ds),
    memberchk(decide(3, R, _, _), Ds).

test(every_object_decided_once, Ids == [1, 2, 3, 4]) :-
    both_ready(Bs), decisions(Bs, Ds),
    findall(Id, member(decide(Id, _, _, _), Ds), Ids0), msort(Ids0, Ids).

test(no_robot_for_confidential_mail_while_r1_is_stopped,
     W == "no robot may take object 2 now: r1 is stopped (braked); r2 has no locked drawer") :-
    decisions([robot(r1, stopped("braked"), at(secretaryDesk, 0), []), robot(r2, ready, at(secretaryDesk, 0), [])],
              Ds),
    memberchk(decide(2, none, S, P), Ds),
    fleet_policy:decision_words(decide(2, none, S, P), W).

test(the_words_of_a_room_already_visited, W == "object 1 went to r1: r1 goes to Room 8408 already, r2 does not; r1 reaches the receiver's room in about 16 s") :-
    both_ready(Bs), decisions(Bs, Ds),
    memberchk(decide(1, r1, S, P), Ds),
    fleet_policy:decision_words(decide(1, r1, S, P), W).

test(a_room_a_robot_holds_an_object_for, R == r2) :-
    % r2 holds object 9 for Room 8410 already: park's report goes with it, though r2 carries more.
    decisions([robot(r1, ready, at(secretaryDesk, 0), []),
               robot(r2, ready, at(secretaryDesk, 0), [held(9, secretary, '8410', 0)])], Ds),
    memberchk(decide(3, R, _, _), Ds).

test(a_robot_at_the_desk_before_one_out_on_a_round,
     W == "object 3 went to r2: r1 is out on a round; r2 reaches the receiver's room in about 22 s") :-
    % r1 is out with an object for Room 8410: park's report goes with r2, which can leave now.
    decisions([robot(r1, out, at('8408', 5), [held(9, secretary, '8410', 5)]),
               robot(r2, ready, at(secretaryDesk, 0), [])], Ds),
    memberchk(decide(3, r2, S, P), Ds),
    fleet_policy:decision_words(decide(3, r2, S, P), W).

test(confidential_mail_waits_for_the_drawer_out_on_a_round, R == r1) :-
    decisions([robot(r1, out, at('8408', 5), []), robot(r2, ready, at(secretaryDesk, 0), [])], Ds),
    memberchk(decide(2, R, _, _), Ds).

test(a_receiver_without_a_room_is_said_so,
     W == "object 7 went to r1: r2 carries as many (0), and r1 comes first in the world file; the receiver has no room in the person facts") :-
    travel(T),
    fleet_policy:assignment([request(7, deliverObject, secretary, nobody, none, none, item('Mail', false, false))],
                            [robot(r1, ready, at(secretaryDesk, 0), []), robot(r2, ready, at(secretaryDesk, 0), [])],
                            T, [D]),
    fleet_policy:decision_words(D, W).

:- end_tests(fleet_policy).
