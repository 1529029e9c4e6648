package kbh.server;

import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;
import java.util.List;

/** What the API sends and takes, as JSON (snake_case field names). */
public final class Views {
    private Views() {
    }

    /** POST /api/login. */
    public record LoginBody(String user, String secret) {
    }

    /** 200 of POST /api/login. */
    public record LoginReply(String token, String user, String role, String expires) {
    }

    /** An office object's three attributes. */
    public record Item(String category, Boolean confidential, Boolean urgent) {
    }

    /** POST /api/requests: a hospital request names from and to; an office request names its item. */
    public record NewRequest(String service, @JsonProperty("for") String requestedFor, String from, String to,
            Item item) {
    }

    /**
     * GET /api/me: who the token belongs to, and what the access policy lets them do, so that a panel offers
     * only those actions (each asked of the Executive Supervisor's door, as the action itself would be).
     *
     * @param may "request" when the Policy-Base offers the user a service, then each robot command the door
     *     lets through (schedule, reschedule, start, stop, brake, release), "see_plan", "manage_users"
     */
    public record MeView(String user, String role, List<String> may) {
    }

    /**
     * GET /api/why: the Policy-Base's explanation of the plan, line by line, and the lines about each request of
     * the plan in force, in the plan's order, as the setting picks them (the hospital's steps name their
     * request; the office's name the receiver).
     */
    public record WhyView(List<String> lines, List<WhyAbout> about) {
    }

    /** The lines of the explanation about one request of the plan. */
    public record WhyAbout(long request, List<String> lines) {
    }

    /** A request as the caller may see it. */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record RequestView(long id, String service, String requestedBy, String requestedFor, String from,
            String to, Item item, String state, String reason, Boolean mayCancel, EtaView eta, String robot) {
    }

    /**
     * When the robot expects to have served a request (its last visit of the plan), and where that comes from.
     *
     * @param t simulated seconds
     * @param fromExperience true when every leg up to it has a learned duration
     * @param source said to people: "from experience: 6 legs driven before" or "straight-line estimate"
     */
    public record EtaView(long request, double t, String clock, boolean fromExperience, String source) {
        static EtaView of(long request, kbh.memory.Eta eta) {
            return new EtaView(request, eta.simMs() / 1000.0, kbh.util.Timeline.clock(eta.simMs()),
                    eta.fromExperience(), eta.source());
        }
    }

    /** The plan in force: the request ids in the order they are served, and the visits still ahead. */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record PlanView(List<Long> order, String summary, List<VisitView> visitsAhead, String refusal,
            List<EtaView> etas, List<RobotPlanView> robots) {
    }

    /** One robot's plan in a fleet: what it holds, in the order it serves it. */
    public record RobotPlanView(String robot, List<Long> order, String summary, List<VisitView> visitsAhead,
            String refusal, List<EtaView> etas) {
    }

    /** One visit of the plan: a place and the requests served there. */
    public record VisitView(String place, List<Long> requests) {
    }

    /** The robot: the supervisor's state, its pose in simulated time, and what it does. */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record RobotView(String state, boolean serviceStarted, double x, double y, double yawDeg, double t,
            String clock, String activity, String target, Long serving, String name) {
    }

    /** A person who may be served or log in. */
    public record PersonView(String id, String description) {
    }

    /** A place of the world. */
    public record PlaceView(String name, int id, String label, double x, double y) {
    }

    /** The floor plan: bounds [min x, min y, max x, max y] in metres, walls, places, the start point's name. */
    public record WorldView(String setting, String file, List<Double> bounds, List<WallView> walls,
            List<PlaceView> places, String start) {
    }

    /** A wall: its centre, size and rotation (degrees). */
    public record WallView(double cx, double cy, double width, double height, double yawDeg) {
    }

    /** A service the caller may request. */
    @JsonInclude(JsonInclude.Include.NON_EMPTY)
    public record ServiceView(String service, String words, @JsonProperty("console_word") String consoleWord) {
    }

    /**
     * The request form (the setting contract's form/1): every front-end draws its fields from it.
     *
     * @param requesters who enters requests for others at a desk (the office's secretary): the form's receivers
     *     are the people but these
     */
    public record FormView(String usage, List<kbh.planner.FormLayout.Field> fields,
            List<kbh.planner.FormLayout.Flag> flags, List<kbh.planner.FormLayout.Plain> plain,
            java.util.Map<String, String> fixed, List<String> requesters) {
    }

    /** One line of the audit log. */
    public record AuditView(String at, String user, String action, String outcome, String rule, String detail) {
    }

    /** Every error: one sentence, and the Policy-Base rule when one refused. */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record ErrorView(String error, String rule) {
    }

    /** The answer to a robot command (schedule, start, brake...). */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record CommandReply(String command, boolean done, String message, String state) {
    }
}
