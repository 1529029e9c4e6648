package kbh.planner;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.jpl7.Atom;
import org.jpl7.Compound;
import org.jpl7.Term;

/**
 * The Policy-Base's fleet policy (fleet_policy.P): which robot of a fleet holds which request, and why, in the
 * policy's words. The KB Planner asks it in one goal for every request to decide; each robot then plans what it
 * holds by the setting's own policies. Mechanism only: the rule, the robots' equipment and the sentences are the
 * module's.
 */
public final class FleetPolicy {
    private final KBPlanner kb;

    /**
     * A robot as the policy weighs it.
     *
     * @param name the robot's name in the world file
     * @param stoppedWhy null when the robot is in service; else why it is stopped (braked, faulted)
     * @param out whether it is out on a round (where the setting plans rounds: what it takes now waits for its
     *     next start)
     * @param startPlace where its work begins: the place it stands at, or the stop it drives to
     * @param startSeconds when, from now
     * @param held what it holds, in its plan's order
     */
    public record Robot(String name, String stoppedWhy, boolean out, String startPlace, double startSeconds,
            List<Held> held) {
        public Robot {
            held = List.copyOf(held);
        }

        /** @return where it will have served all it holds */
        public String freePlace() {
            return held.isEmpty() ? startPlace : held.get(held.size() - 1).endPlace();
        }

        /** @return when it will have served all it holds, seconds from now */
        public double freeSeconds() {
            return held.stream().mapToDouble(Held::endSeconds).max().orElse(startSeconds);
        }
    }

    /**
     * A request a robot holds.
     *
     * @param id the request
     * @param by who asked (the setting's priorities rank them)
     * @param endPlace where its service ends
     * @param endSeconds when, from now, by the robot's plan
     */
    public record Held(long id, String by, String endPlace, double endSeconds) {
    }

    /**
     * A leg's travel time, learned or the straight line.
     *
     * @param from a place name
     * @param to a place name
     * @param seconds how long the robot takes
     */
    public record Travel(String from, String to, double seconds) {
    }

    /**
     * One decision.
     *
     * @param requestId the request
     * @param robot the robot that holds it, or null when no robot may take it now
     * @param words the policy's sentence for it
     */
    public record Decision(long requestId, String robot, String words) {
    }

    /** @throws PolicyException when the Policy-Base has no fleet policy */
    public FleetPolicy(KBPlanner kb) {
        if (!kb.holds("current_predicate(fleet_policy:assignment/4)")) {
            throw new PolicyException("the Policy-Base in " + kb.policyDir() + " has no fleet policy: a world with"
                    + " several robots needs fleet_policy:assignment/4 (src/main/prolog/hospital/fleet_policy.P)");
        }
        this.kb = kb;
    }

    /**
     * @param requests the requests to decide, any order (the policy orders them)
     * @param robots every robot of the fleet, in the world's order
     * @param travel the travel times between the places involved
     * @return one decision per request, in the order the policy decided them
     */
    public List<Decision> assign(List<SettingContract.Req> requests, List<Robot> robots, List<Travel> travel) {
        Term rs = org.jpl7.Util.termArrayToList(requests.stream().map(SettingContract::term).toArray(Term[]::new));
        Term bots = org.jpl7.Util.termArrayToList(robots.stream().map(FleetPolicy::term).toArray(Term[]::new));
        Term legs = org.jpl7.Util.termArrayToList(travel.stream().map(t -> (Term) new Compound("travel",
                new Term[] {new Atom(t.from()), new Atom(t.to()), new org.jpl7.Float(t.seconds())})).toArray(Term[]::new));
        Map<String, Term> r = kb.once("fleet_policy:assignment(?, ?, ?, D0),"
                + " findall(d(Id, R, W), (member(D, D0), D = decide(Id, R, _, _), fleet_policy:decision_words(D, W)), L)",
                rs, bots, legs);
        if (r == null) {
            throw new PolicyException("fleet_policy:assignment/4 has no answer for " + requests.size()
                    + " request(s) and " + robots.size() + " robot(s)");
        }
        List<Decision> out = new ArrayList<>();
        for (Term d : Terms.list(r.get("L"))) {
            String robot = d.arg(2).name();
            out.add(new Decision(d.arg(1).longValue(), robot.equals("none") ? null : robot, Terms.text(d.arg(3))));
        }
        return out;
    }

    /** @return whether the robot has what the service needs (robot_equipment/2, service_needs/2) */
    public boolean mayCarry(String robot, String service) {
        return kb.holds("fleet_policy:may_carry(?, ?)", new Atom(robot), new Atom(service));
    }

    /** @return whether the request under way on a robot that stops goes to another robot (else it stays) */
    public boolean handsOnWhenStopped(String service) {
        // Asked with the answer open, so that a clause that answers stay is never passed over for a later one.
        return kb.holds("fleet_policy:under_way_when_stopped(?, W), W == hand_on", new Atom(service));
    }

    private static Term term(Robot r) {
        // ready, out (on a round) or stopped(Why): a fleet policy that plans no rounds never meets out.
        Term state = r.stoppedWhy() != null ? new Compound("stopped", new Term[] {new Atom(r.stoppedWhy(), "string")})
                : new Atom(r.out() ? "out" : "ready");
        Term start = new Compound("at", new Term[] {place(r.startPlace()), new org.jpl7.Float(r.startSeconds())});
        Term held = org.jpl7.Util.termArrayToList(r.held().stream().map(h -> (Term) new Compound("held", new Term[] {
            Terms.integer(h.id()), new Atom(h.by()), place(h.endPlace()), new org.jpl7.Float(h.endSeconds())}))
                .toArray(Term[]::new));
        return new Compound("robot", new Term[] {new Atom(r.name()), state, start, held});
    }

    private static Term place(String name) {
        return new Atom(name == null ? "none" : name);
    }
}
