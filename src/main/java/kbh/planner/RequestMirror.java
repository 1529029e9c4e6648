package kbh.planner;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.jpl7.Atom;
import org.jpl7.Term;

/**
 * The request list of the setting contract's last question, kept on Prolog's side (kbh_java:kbh_requests/4):
 * a question about the same requests and one more, or one fewer, sends what changed, not a thousand request terms
 * through JPL (issue 28: most of an intake's time at 1,000 outstanding was carrying them). The contract's predicates
 * still get their requests as an argument; only the way there is shorter.
 */
final class RequestMirror {
    private static final java.util.concurrent.atomic.AtomicInteger KEYS = new java.util.concurrent.atomic.AtomicInteger();
    private static final Atom ALL = new Atom("all");
    private final KBPlanner kb;
    /** Whose list it is on Prolog's side: every contract of a fleet keeps its own. */
    private final Atom key = new Atom("contract_" + KEYS.incrementAndGet());
    /** What Prolog keeps under the key, or null when that is not known (after a failed question). */
    private List<SettingContract.Req> kept;
    /** Request terms sent so far, for the test that counts them. */
    private long sent;

    RequestMirror(KBPlanner kb) {
        this.kb = kb;
    }

    /**
     * Asks goal, whose variable {@code _Rs} (not returned: a variable of an underscore name is not read back) is the request list and whose {@code ?} are args, in turn.
     *
     * @return the answer's bindings, or null when the goal has no answer
     */
    synchronized Map<String, Term> once(String goal, List<SettingContract.Req> requests, Term... args) {
        Term[] change = change(requests);
        Term[] all = new Term[args.length + 3];
        all[0] = key;
        System.arraycopy(change, 0, all, 1, 2);
        System.arraycopy(args, 0, all, 3, args.length);
        List<SettingContract.Req> now = List.copyOf(requests);
        kept = null; // unknown until the question has answered
        Map<String, Term> answer = kb.once("kbh_java:kbh_requests(?, ?, ?, _Rs), " + goal, all);
        kept = answer == null || !uniqueIds(now) ? null : now;
        return answer;
    }

    /**
     * @return Drop and Add for kbh_requests/4: the ids gone since the list kept and the requests after those that
     *     stayed in order; all and the whole list when that is shorter to say, or nothing is kept
     */
    private Term[] change(List<SettingContract.Req> requests) {
        if (kept != null) {
            List<Term> drop = new ArrayList<>();
            int same = 0;
            for (SettingContract.Req r : kept) {
                if (same < requests.size() && requests.get(same).equals(r)) {
                    same++;
                } else {
                    drop.add(Terms.integer(r.id()));
                }
            }
            int added = requests.size() - same;
            if (drop.size() + added <= 8 + requests.size() / 4 && uniqueIds(requests)) { // else sent whole
                sent += added;
                return new Term[] {org.jpl7.Util.termArrayToList(drop.toArray(Term[]::new)),
                    SettingContract.list(requests.subList(same, requests.size()))};
            }
        }
        sent += requests.size();
        return new Term[] {ALL, SettingContract.list(requests)};
    }

    /** @return how many request terms crossed JPL so far */
    synchronized long sent() {
        return sent;
    }

    /** Dropping goes by id: a list with an id twice is sent whole. */
    private static boolean uniqueIds(List<SettingContract.Req> requests) {
        Set<Long> ids = new HashSet<>();
        for (SettingContract.Req r : requests) {
            if (!ids.add(r.id())) {
                return false;
            }
        }
        return true;
    }
}
