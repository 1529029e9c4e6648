package kbh.fleet;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import kbh.memory.EtaEstimator;
import kbh.planner.FleetPolicy;
import kbh.planner.SettingContract;
import kbh.sim.SimWorld;
import kbh.supervisor.Ack;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.PlannerLane;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
import kbh.supervisor.RequestManager;
import kbh.util.EventKind;
import kbh.util.Timeline;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * A fleet: several robots on one floor, each with its own Executive Supervisor and Controller, under one
 * Policy-Base. A request goes to the robot the fleet policy names (fleet_policy.P); that robot plans what it holds
 * by the setting's policies. When a robot stops (a brake, a fault) what it has not begun goes to the others, and so
 * does the request under way where the policy says; when it is released it takes requests again.
 *
 * <p>Every method runs on the floor's stepping thread, while every robot's thread waits for the step (a scripted
 * panel's line, {@link #settle()}), so the same scenario decides the same way in every run.
 */
public final class Fleet {
    /** One robot of the fleet: its name in the world file, its supervisor, its body on the floor. */
    public record Member(String name, ExecutiveSupervisor supervisor, SimWorld sim) {
    }

    private final List<Member> robots;
    private final PlannerLane lane;
    private final FleetPolicy policy;
    private final Assigner rule;
    /** Wall-clock time of each decision, nanoseconds (the fleet benchmark's decision time). */
    private final List<Long> decisionNanos = new ArrayList<>();
    private final Timeline timeline;
    private final WorldModel world;
    /** Which robot holds each request the fleet took, in the order they were taken. */
    private final Map<Long, String> holder = new LinkedHashMap<>();
    /** Requests no robot may take now, with the policy's sentence. */
    private final Map<Long, Request> waiting = new LinkedHashMap<>();
    private final Map<Long, String> decisions = new LinkedHashMap<>();
    /** Who asked each request the fleet took (the quota counts a user's requests over every robot). */
    private final Map<Long, String> askedBy = new LinkedHashMap<>();
    /** Every request as it was posted, by id: what a robot's door takes when the fleet hands it on. */
    private final Map<Long, RequestForm> posted = new HashMap<>();
    /** Robots that are stopped, and why; changes heard from their timelines, applied at the next settle. */
    private final Map<String, String> stopped = new LinkedHashMap<>();
    private final Map<String, String> heardStopped = new ConcurrentHashMap<>();
    private final Set<String> heardReleased = ConcurrentHashMap.newKeySet();
    private long nextId = 1;
    /** Set when the run ends: robots that stop from then on are shutting down, and nothing is handed on. */
    private volatile boolean ending;

    /**
     * @param robots the robots, in the world file's order, their supervisors not yet activated
     * @param lane the planner lane their supervisors share; the fleet asks its policy there too
     * @param policy the Policy-Base's fleet policy: what becomes of a stopped robot's request under way
     * @param rule who names the robot of each request: the policy's, or a benchmark's baseline
     * @param timeline where the fleet's own decisions are recorded
     */
    public Fleet(List<Member> robots, PlannerLane lane, FleetPolicy policy, Assigner rule, Timeline timeline) {
        this.robots = List.copyOf(robots);
        this.lane = lane;
        this.policy = policy;
        this.rule = rule;
        this.timeline = timeline;
        this.world = robots.get(0).sim().model();
        for (Member m : this.robots) {
            m.supervisor().timeline().onEvent(e -> {
                if (e.kind() == EventKind.FAULT) {
                    heardStopped.put(m.name(), "a fault: " + e.text().replaceFirst("^Robot braked: ", ""));
                } else if (e.kind() == EventKind.BRAKED) {
                    heardStopped.put(m.name(), "braked: " + e.text().replaceFirst("^Emergency brake: ", ""));
                } else if (e.kind() == EventKind.RELEASED) {
                    heardReleased.add(m.name());
                }
            });
        }
    }

    public List<Member> robots() {
        return robots;
    }

    /** @return the robot of this name, or null */
    public Member robot(String name) {
        return robots.stream().filter(m -> m.name().equals(name)).findFirst().orElse(null);
    }

    /** @return which robot holds each request taken (null for one that waits), in the order taken */
    public Map<Long, String> holders() {
        return java.util.Collections.unmodifiableMap(holder);
    }

    /** @return the policy's last sentence for each request: who holds it and why */
    public Map<Long, String> decisions() {
        return java.util.Collections.unmodifiableMap(decisions);
    }

    /** The run is over: from now on the fleet decides nothing (its robots are being halted). */
    public void end() {
        ending = true;
    }

    /** @return who asked each request the fleet took, by id */
    public Map<Long, String> askedBy() {
        return java.util.Collections.unmodifiableMap(askedBy);
    }

    /** @return how long each decision took, wall-clock nanoseconds, in the order made */
    public List<Long> decisionNanos() {
        return List.copyOf(decisionNanos);
    }

    /**
     * A person's request: the fleet policy names the robot, whose door then takes it as a lone robot's would
     * (the access policy, the setting's intake) and plans it.
     *
     * @return the door's answer; a request no robot may take now is accepted and waits
     */
    public Ack submit(RequestForm typed) {
        return submitAll(List.of(typed)).get(0);
    }

    /**
     * Requests that arrive together (an office's start sends what the secretary entered at once): the fleet policy
     * decides them in one question, so that what it gives one robot counts when it decides the next (an office's
     * objects for one room go on one robot). Each is then taken as {@link #submit} takes one.
     *
     * @return the door's answer to each, in the order given
     */
    public List<Ack> submitAll(List<RequestForm> forms) {
        Ack[] out = new Ack[forms.size()];
        List<Request> taken = new ArrayList<>();
        List<Integer> at = new ArrayList<>();
        for (int i = 0; i < forms.size(); i++) {
            RequestForm typed = forms.get(i);
            Ack overQuota;
            try {
                // A form with an id was taken once already (a server's replay after a restart): as at a lone robot's
                // door, it does not count against the quota a second time.
                overQuota = typed.id() != 0 ? null : quota(typed.requestedBy());
            } catch (java.util.concurrent.CompletionException e) {
                out[i] = Ack.refused(Ack.Kind.POLICY, "the access policy did not answer: "
                        + kbh.util.Failures.describe(e.getCause()), null, null);
                continue;
            }
            if (overQuota != null) {
                out[i] = overQuota; // no id, as at a lone robot's door
                continue;
            }
            // A request given with its id (the server's journal after a restart) keeps it; a new one takes the next.
            long id = typed.id() != 0 ? typed.id() : nextId;
            nextId = Math.max(nextId, id + 1);
            askedBy.put(id, typed.requestedBy());
            posted.put(id, typed);
            String service = robots.get(0).supervisor().setting().serviceNamed(typed.service());
            taken.add(new Request(id, service == null ? typed.service() : service, typed.requestedBy(),
                    typed.requestedFor(), typed.from(), typed.to(), typed.item()));
            at.add(i);
        }
        if (taken.isEmpty()) {
            return java.util.Arrays.asList(out);
        }
        Map<Long, FleetPolicy.Decision> decided = new HashMap<>();
        try {
            decide(taken).forEach(d -> decided.put(d.requestId(), d));
        } catch (java.util.concurrent.CompletionException e) {
            // A fleet policy that fails to answer refuses the requests with its reason; no robot moves for them.
            String why = "the fleet policy did not answer: " + kbh.util.Failures.describe(e.getCause());
            for (int k = 0; k < taken.size(); k++) {
                long id = taken.get(k).id();
                timeline.add(now(), EventKind.PLANNER_ERROR, "Fleet: request " + id + " refused: " + why, id);
                out[at.get(k)] = Ack.refused(Ack.Kind.POLICY, why, null, null);
            }
            return java.util.Arrays.asList(out);
        }
        for (int k = 0; k < taken.size(); k++) {
            Request r = taken.get(k);
            FleetPolicy.Decision d = decided.get(r.id());
            if (d == null) {
                throw new kbh.planner.PolicyException("fleet_policy:assignment/4 decided nothing about request "
                        + r.id());
            }
            try {
                out[at.get(k)] = place(r, d, true);
            } catch (RuntimeException e) {
                // Its robot's journal could not record it (a full disk): taken nowhere, so the fleet forgets it too.
                holder.remove(r.id());
                waiting.remove(r.id());
                askedBy.remove(r.id());
                posted.remove(r.id());
                decisions.remove(r.id());
                throw e;
            }
        }
        return java.util.Arrays.asList(out);
    }

    /** The next new request takes this id or a later one (a server's journal numbers on from its last request). */
    public void numberFrom(long first) {
        nextId = Math.max(nextId, first);
    }

    /** Told of the requests the fleet keeps itself: those that wait for a robot (a server journals them). */
    public interface Listener {
        /** A request waits for a robot that may take it (it was accepted, or its robot stopped). */
        void waits(Request r);

        /** A request that waited was withdrawn. */
        void withdrawn(long id, String by);

        /** A request that waited could not be taken by the robot it went to, and fails (why: a sentence). */
        void failed(long id, String why);
    }

    private Listener listener = new Listener() {
        @Override
        public void waits(Request r) {
        }

        @Override
        public void withdrawn(long id, String by) {
        }

        @Override
        public void failed(long id, String why) {
        }
    };

    /** @param l told of waiting requests, on the stepping thread, before the fleet's answer goes out */
    public void listen(Listener l) {
        listener = l;
    }

    /**
     * The access policy's quota over the whole fleet: a user's requests still to be served, on every robot and
     * waiting, count (each robot's door takes the fleet's requests with their ids, as handed in already).
     *
     * @return the refusal, or null when the user may ask
     */
    private Ack quota(String user) {
        long mine = askedBy.entrySet().stream().filter(e -> e.getValue().equals(user))
                .filter(e -> waiting.containsKey(e.getKey()) || outstanding(e.getKey())).count();
        kbh.supervisor.Door.Refusal full = lane.ask(() -> robots.get(0).supervisor().door().quota(user, mine)).join();
        return full == null ? null : Ack.refused(Ack.Kind.QUOTA, full.sentence(), full.rule(), null);
    }

    private boolean outstanding(long id) {
        RequestManager.Entry e = entry(id);
        return e != null && e.status().outstanding();
    }

    private long now() {
        return Math.round(robots.get(0).sim().time() * 1000);
    }

    /**
     * Applies the robots' stops and releases heard since the last step. What a stopped robot holds and another
     * may take goes to that robot; what no other may take stays with it until it is released. Requests that wait
     * for a robot are decided again whenever a robot stops or is released.
     */
    public void settle() {
        if (ending) {
            return;
        }
        boolean changed = false;
        Map<Long, String> heldBy = new LinkedHashMap<>();
        List<Request> again = new ArrayList<>();
        for (Member m : robots) {
            if (!m.supervisor().robotControllerRunning() && !heardStopped.containsKey(m.name())
                    && !stopped.containsKey(m.name()) && m.sim().steps() > 0) {
                heardStopped.put(m.name(), "its controller stopped");
            }
            boolean releasedNow = heardReleased.remove(m.name());
            String why = heardStopped.remove(m.name());
            if (why != null && releasedNow && !stopped.containsKey(m.name())) {
                continue; // braked and released within one step: nothing to hand on
            }
            if (why != null && !stopped.containsKey(m.name())) {
                stopped.put(m.name(), why);
                changed = true;
                for (Request r : movable(m)) {
                    heldBy.put(r.id(), m.name());
                    again.add(r);
                }
            }
            if (releasedNow && why == null && m.supervisor().robotControllerRunning()) {
                changed |= stopped.remove(m.name()) != null;
            }
        }
        again.addAll(waiting.values());
        if (!changed || again.isEmpty()) {
            return;
        }
        Map<Long, Request> byId = new LinkedHashMap<>();
        again.forEach(r -> byId.put(r.id(), r));
        List<FleetPolicy.Decision> decided;
        try {
            decided = decide(List.copyOf(byId.values()));
        } catch (java.util.concurrent.CompletionException e) {
            // Nothing moves: each request stays with the robot that holds it, or waits, and the timeline says why.
            timeline.add(now(), EventKind.PLANNER_ERROR, "Fleet: the fleet policy did not answer ("
                    + kbh.util.Failures.describe(e.getCause()) + "); every request stays where it is");
            return;
        }
        for (FleetPolicy.Decision d : decided) {
            Request r = byId.get(d.requestId());
            String from = heldBy.get(r.id());
            if (from == null) {
                waiting.remove(r.id());
                Ack ack;
                try {
                    ack = place(r, d, false);
                } catch (RuntimeException e) {
                    // Its robot's journal could not take it: it waits on, to be decided again at the next change.
                    holder.put(r.id(), null);
                    waiting.put(r.id(), r);
                    timeline.add(now(), EventKind.PLANNER_ERROR, "Fleet: request " + r.id() + " waits on: "
                            + d.robot() + " could not take it (" + kbh.util.Failures.describe(e) + ")", r.id());
                    continue;
                }
                if (!ack.accepted() && d.robot() != null) {
                    refusedAfterWaiting(r, d.robot(), ack);
                }
            } else if (d.robot() == null || d.robot().equals(from)) {
                record(r.id(), EventKind.HANDED_ON, "Fleet: request " + r.id() + " stays with " + from + " until it"
                        + " is released; " + d.words(), d.words());
            } else if (robot(d.robot()).supervisor().requests().entry(r.id()) != null) {
                // That robot held it once and gave it away: its record keeps the id, so it cannot take it again.
                record(r.id(), EventKind.HANDED_ON, "Fleet: request " + r.id() + " stays with " + from + " until it"
                        + " is released; " + d.robot() + " held it before and cannot take it again", d.words());
            } else {
                handOn(r, from, d);
            }
        }
    }

    /**
     * Hands a stopped robot's request to another: accepted there first, then taken off the stopped robot, so that
     * a refusal at the other robot's door leaves it where it was, and no moment finds it nowhere.
     */
    private void handOn(Request r, String from, FleetPolicy.Decision d) {
        Ack ack = place(r, d, false);
        if (!ack.accepted()) {
            holder.put(r.id(), from);
            record(r.id(), EventKind.HANDED_ON, "Fleet: request " + r.id() + " stays with " + from + ": " + d.robot()
                    + " refused it (" + ack.message() + ")", d.words());
            return;
        }
        kbh.supervisor.CancelResult c = robot(from).supervisor().cancelAsOperator(r.id(),
                "the fleet, which hands it to " + d.robot()).join();
        if (c != kbh.supervisor.CancelResult.CANCELLED) {
            timeline.add(now(), EventKind.PLANNER_ERROR, "Fleet: request " + r.id() + " went to " + d.robot()
                    + " but " + from + " could not give it up (" + c + ")", r.id());
        }
    }

    /** What a stopped robot may give away: every request it has not begun, and the one under way if the policy says. */
    private List<Request> movable(Member m) {
        List<Request> out = new ArrayList<>();
        RequestManager.View held = m.supervisor().requests();
        // Where the setting plans rounds (the office), what a robot out on a round carries is loaded on it: under way.
        Set<Long> loaded = m.supervisor().plansRounds() && m.supervisor().roundUnderWay()
                ? new HashSet<>(m.supervisor().roundRequests()) : Set.of();
        for (Request r : held.outstanding()) {
            boolean underWay = held.entry(r.id()).status() == RequestManager.Status.IN_SERVICE
                    || loaded.contains(r.id());
            if (!underWay || lane.ask(() -> policy.handsOnWhenStopped(r.service())).join()) {
                out.add(r);
            } else {
                record(r.id(), EventKind.HANDED_ON, "Fleet: request " + r.id() + " stays with " + m.name() + " until it"
                        + " is released: it is under way, and the fleet policy keeps a " + r.service() + " under way"
                        + " with its robot (under_way_when_stopped/2)", decisions.get(r.id()));
            }
        }
        return out;
    }

    private void record(long id, EventKind kind, String text, String words) {
        decisions.put(id, words);
        timeline.add(now(), kind, text, id);
    }

    /**
     * A request that waited was refused by the door of the robot it went to (the setting's intake found it the
     * same as one that robot holds, say): it fails with that door's reason, said on the timeline and to the
     * listener, so that the request accepted while it waited is not left nowhere.
     */
    private void refusedAfterWaiting(Request r, String robot, Ack ack) {
        holder.remove(r.id());
        String why = robot + " refused it when it was taken from the waiting list: " + ack.message();
        decisions.put(r.id(), "request " + r.id() + " failed: " + why);
        timeline.add(now(), EventKind.REFUSED, "Fleet: request " + r.id() + " failed: " + why, r.id());
        listener.failed(r.id(), why);
    }

    /**
     * The request goes where the decision says: to a robot's door, or to wait for one. A new request that waits is
     * first weighed by a robot's door without being taken (the same Policy-Base's answer as if a robot took it).
     *
     * @param isNew a request just asked for (not one handed on, nor one that waited)
     */
    private Ack place(Request r, FleetPolicy.Decision d, boolean isNew) {
        boolean first = holder.get(r.id()) == null; // a new request, or one that waited for a robot
        if (d.robot() == null) {
            if (isNew) {
                Ack weighed = robots.get(0).supervisor().checkOnly(form(r), othersOutstanding(r.id(),
                        robots.get(0).name())).join(); // that door weighs its own requests itself
                if (!weighed.accepted()) {
                    return refusedAtTheDoor(r, null, weighed);
                }
            }
            record(r.id(), first ? EventKind.ASSIGNED : EventKind.HANDED_ON, "Fleet: " + d.words(), d.words());
            listener.waits(r); // first: a request its journal could not record is not kept waiting either
            holder.put(r.id(), null);
            waiting.put(r.id(), r);
            return Ack.accepted(r.id(), "request " + r.id() + " accepted; it waits for a robot", null);
        }
        record(r.id(), first ? EventKind.ASSIGNED : EventKind.HANDED_ON, "Fleet: " + d.words(), d.words());
        holder.put(r.id(), d.robot());
        Ack ack = robot(d.robot()).supervisor().submit(form(r), othersOutstanding(r.id(), d.robot())).join();
        if (!ack.accepted() && isNew) {
            return refusedAtTheDoor(r, d.robot(), ack);
        }
        if (!ack.accepted() && !first) {
            // Its door refused what another robot's took: said, and kept on record as that robot's refusal.
            timeline.add(now(), EventKind.REFUSED, "Fleet: " + d.robot()
                    + " refused request " + r.id() + ": " + ack.message(), r.id());
        }
        return ack;
    }

    /**
     * A new request the door refused. Refused before it took an id (a malformed form, the access policy): as at a
     * lone robot's door, it gets none, and the next request the number this one had. Refused by the Policy-Base
     * with its id: it keeps the number, and the refusal is said where the robot's door would say it.
     *
     * @param robot the robot whose door took it, or null when it was only weighed (it would have waited)
     */
    private Ack refusedAtTheDoor(Request r, String robot, Ack ack) {
        if (ack.requestId() == 0) {
            holder.remove(r.id());
            askedBy.remove(r.id());
            decisions.remove(r.id());
            if (r.id() == nextId - 1) {
                nextId--;
            }
        } else if (robot == null) { // (a robot's refusal stays on record as that robot's, as its timeline says)
            holder.remove(r.id());
            decisions.put(r.id(), "request " + r.id() + " refused: " + ack.message());
            timeline.add(now(), EventKind.REFUSED, "Fleet: request " + r.id() + " refused: " + ack.message(), r.id());
        }
        return ack;
    }

    /**
     * @return what the other robots hold outstanding and what waits for a robot, but this request itself (on the
     *     robot it is handed on from, it is outstanding until the new robot has it)
     */
    private List<Request> othersOutstanding(long id, String to) {
        List<Request> out = new ArrayList<>();
        for (Member m : robots) {
            if (!m.name().equals(to)) {
                m.supervisor().requests().outstanding().stream().filter(x -> x.id() != id).forEach(out::add);
            }
        }
        waiting.values().stream().filter(x -> x.id() != id).forEach(out::add);
        return out;
    }

    /**
     * @return the request as it was posted, with its id: what a robot's door takes (a robot's own record of it may
     *     carry what its intake added, such as the office's start point and room, which a door refuses in a form)
     */
    private RequestForm form(Request r) {
        RequestForm p = posted.get(r.id());
        return p != null ? new RequestForm(r.id(), p.requestedBy(), p.service(), p.requestedFor(), p.from(), p.to(),
                p.item()) : new RequestForm(r.id(), r.requestedBy(), r.service(), r.requestedFor(), r.from(), r.to(),
                r.item());
    }

    /** Asks the rule, on the planner lane, about these requests with the robots as they are now. */
    private List<FleetPolicy.Decision> decide(List<Request> requests) {
        long t0 = System.nanoTime();
        List<FleetPolicy.Robot> bots = new ArrayList<>();
        Set<String> places = new HashSet<>();
        for (Member m : robots) {
            FleetPolicy.Robot bot = weigh(m);
            places.add(bot.startPlace());
            bot.held().forEach(h -> places.add(h.endPlace()));
            bots.add(bot);
        }
        for (Request r : requests) {
            places.add(r.from());
            places.add(r.to());
            if (r.from() == null || r.to() == null) {
                // Where it goes is the policy's to say (an office's object goes to its receiver's room): every leg.
                world.places().forEach(p -> places.add(p.name()));
            }
        }
        List<FleetPolicy.Travel> travel = travel(places);
        List<SettingContract.Req> reqs = requests.stream().map(r -> new SettingContract.Req(r.id(), r.service(),
                r.requestedBy(), r.requestedFor(), r.from(), r.to(), r.item() == null ? null
                : new SettingContract.Item(r.item().category(), r.item().confidential(), r.item().urgent()))).toList();
        List<FleetPolicy.Decision> out = lane.ask(() -> rule.assign(reqs, bots, travel)).join();
        decisionNanos.add(System.nanoTime() - t0);
        return out;
    }

    /**
     * The robot as a rule weighs it: where its next piece of work can begin (the end of the leg under way, or where
     * it stands) and when, and each request it holds with where and when it ends, in its plan's order.
     */
    private FleetPolicy.Robot weigh(Member m) {
        return weigh(m.name(), stopped.get(m.name()), m.supervisor(), world);
    }

    /**
     * A robot as a fleet rule weighs it (also a robot of a fleet whose processes share a database, which publishes
     * itself so), its times in seconds from now.
     *
     * @param stoppedWhy why it takes no requests now, or null
     */
    public static FleetPolicy.Robot weigh(String name, String stoppedWhy, ExecutiveSupervisor es, WorldModel world) {
        long now = Math.round(es.robot().time() * 1000);
        ExecutiveSupervisor.WorkStart start = es.workStart();
        String startPlace = start.place() != null ? start.place() : nearestPlace(es.robot(), world);
        double startSeconds = start.seconds();
        List<FleetPolicy.Held> held = new ArrayList<>();
        RequestManager.View view = es.requests();
        Map<Long, kbh.memory.Eta> etas = es.etas();
        for (Map.Entry<Long, kbh.memory.Eta> e : etas.entrySet()) {
            Request r = view.get(e.getKey());
            if (r != null && view.isOutstanding(r.id())) {
                held.add(new FleetPolicy.Held(r.id(), r.requestedBy(), r.to(),
                        Math.max(0, e.getValue().simMs() - now) / 1000.0));
            }
        }
        // What it holds and has not planned yet (an office robot plans at its start): it ends no sooner than the
        // robot's work begins.
        for (Request r : view.outstanding()) {
            if (!etas.containsKey(r.id())) {
                held.add(new FleetPolicy.Held(r.id(), r.requestedBy(), r.to(), startSeconds));
            }
        }
        return new FleetPolicy.Robot(name, stoppedWhy, es.plansRounds() && es.roundUnderWay(), startPlace,
                startSeconds, held);
    }

    /** Every leg between the places, learned where the fleet's memory drove it, else the straight line. */
    private List<FleetPolicy.Travel> travel(Set<String> names) {
        return travel(names, world, robots.get(0).supervisor().etaEstimator()); // the fleet shares one memory
    }

    /**
     * @return every leg between the places of the world among names (others and null left out), learned where the
     *     memory drove it, else the straight line: what a fleet rule weighs (also a shared database's fleet's)
     */
    public static List<FleetPolicy.Travel> travel(java.util.Collection<String> names, WorldModel world,
            EtaEstimator eta) {
        List<String> known = names.stream().filter(n -> n != null && world.findPlace(n).isPresent()).sorted().toList();
        List<FleetPolicy.Travel> out = new ArrayList<>();
        for (String a : known) {
            for (String b : known) {
                if (!a.equals(b)) {
                    out.add(new FleetPolicy.Travel(a, b, eta.legSeconds(a, b)));
                }
            }
        }
        return out;
    }

    private static String nearestPlace(kbh.sim.RobotState s, WorldModel world) {
        Place best = null;
        for (Place p : world.places()) {
            if (best == null || Math.hypot(p.x() - s.x(), p.y() - s.y()) < Math.hypot(best.x() - s.x(), best.y() - s.y())) {
                best = p;
            }
        }
        return best.name();
    }

    /** @return the requests that wait for a robot that may take them, by id */
    public Map<Long, Request> waiting() {
        return java.util.Collections.unmodifiableMap(waiting);
    }

    /**
     * Withdraws a request that waits for a robot, if the setting's cancellation policy lets the user, as a robot's
     * door asks it of the requests it holds (a robot's own requests are cancelled at its supervisor).
     *
     * @return UNKNOWN when the request does not wait
     */
    public kbh.supervisor.CancelResult withdrawWaiting(long id, String by) {
        Request r = waiting.get(id);
        if (r == null) {
            return kbh.supervisor.CancelResult.UNKNOWN;
        }
        kbh.supervisor.Setting setting = robots.get(0).supervisor().setting();
        if (!lane.ask(() -> setting.mayCancel(by, r, List.copyOf(waiting.values()))).join()) {
            return kbh.supervisor.CancelResult.NOT_ALLOWED;
        }
        listener.withdrawn(id, by);
        waiting.remove(id);
        holder.remove(id);
        decisions.put(id, "request " + id + " was withdrawn by " + by + " while it waited for a robot");
        timeline.add(now(), EventKind.CANCELLED, "Fleet: request " + id + " withdrawn by " + by + " while it waited"
                + " for a robot", id);
        return kbh.supervisor.CancelResult.CANCELLED;
    }

    /** @return the request's entry at the robot that holds it, or null while it waits */
    public RequestManager.Entry entry(long id) {
        String name = holder.get(id);
        return name == null ? null : robot(name).supervisor().requests().entry(id);
    }
}
