package kbh.hri;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import kbh.hri.remote.RemoteException;
import kbh.hri.remote.RobotClient;
import kbh.supervisor.EmergencyBrake;
import kbh.util.Timeline;
import kbh.planner.FormLayout;
import kbh.world.Place;

/**
 * The same console, as an HRI panel of {@code kbh serve}: it runs no robot
 * of its own but asks the server for everything, as the logged-in user, and
 * prints the events the server streams to it. Two of them at once (a nurses'
 * station, a doctor's office) see the same events and the same plan.
 */
public final class RemoteConsole extends Console {
    private static final Set<String> OPEN = Set.of("accepted", "scheduled", "in_service");
    /** The events that end a request (its row then says completed, failed or cancelled). */
    private static final long STREAM_LAG_MS = 5_000;
    private final Set<Long> endsShown = new java.util.HashSet<>();
    private static final long POLL_MS = 100;

    private final RobotClient server;
    private List<Place> places = List.of();
    /**
     * The services the logged-in user may request, by the word people type (the console word, else the name), from
     * the Policy-Base through the server.
     */
    private final Map<String, String> services = new LinkedHashMap<>();
    private Map<String, String> people = new LinkedHashMap<>();
    /** Whether the server's robot takes a new plan only as it sets off on a round (GET /api/health's replanning). */
    private boolean rounds;
    /** Who enters requests for others at a desk (the office's secretary), through the server. */
    private List<String> requesters = List.of();
    /** The server's request form (its setting contract's form/1), read at log-in; null before. */
    private RequestLine line;
    private AutoCloseable stream;
    private volatile JsonNode robot;

    /** GET /api/form: the server's request form, and who enters requests for others. */
    @com.fasterxml.jackson.annotation.JsonIgnoreProperties(ignoreUnknown = true)
    private record ServedForm(List<FormLayout.Field> fields, List<FormLayout.Flag> flags, List<FormLayout.Plain> plain,
            Map<String, String> fixed, List<String> requesters) {
    }

    public RemoteConsole(ConsoleIo io, RobotClient server) {
        super(io, null);
        this.server = server;
    }

    @Override
    protected String banner() {
        JsonNode h = server.get("/api/health");
        // The server's setting by its folder's name; a server that does not say is "the KBH robot".
        String setting = h.path("setting").asText("");
        rounds = h.path("replanning").asText("").equals("round");
        return "Connected to the KBH " + (setting.isEmpty() ? "" : setting + " ") + "robot at " + server.base() + " (kbh serve). Log in with login"
                + " USER; the secret is asked next.";
    }

    @Override
    protected void login(String id) {
        String secret = io.readSecret("secret for " + id + ": ");
        if (secret == null) {
            return;
        }
        closeStream();
        server.logout();
        user = null;
        JsonNode r = server.login(id, secret);
        user = r.get("user").asText();
        io.println("logged in as " + user + " (" + r.get("role").asText() + ") at " + server.base());
        places = new ArrayList<>();
        for (JsonNode p : server.get("/api/places")) {
            places.add(new Place(p.get("name").asText(), p.get("id").asInt(), p.get("label").asText(),
                    p.get("x").asDouble(), p.get("y").asDouble(), 0));
        }
        services.clear();
        server.get("/api/services").forEach(s -> services.put(s.path("console_word").asText(s.get("service").asText()),
                s.get("service").asText()));
        people = new LinkedHashMap<>();
        for (JsonNode p : server.get("/api/people")) {
            people.put(p.get("id").asText(), p.get("description").asText());
        }
        ServedForm form = server.get("/api/form", ServedForm.class);
        requesters = form.requesters();
        line = new RequestLine(new FormLayout(form.fields(), form.flags(), form.plain(), form.fixed()), new RequestLine.Words() {
                    @Override
                    public Map<String, String> services() {
                        return services;
                    }

                    @Override
                    public List<String> people() {
                        return new ArrayList<>(people.keySet());
                    }

                    @Override
                    public List<String> receivers() {
                        return people().stream().filter(id -> !requesters.contains(id)).toList();
                    }

                    @Override
                    public List<String> places() {
                        return places.stream().map(Place::name).toList();
                    }
                });
        stream = server.events(e -> streamed(e), why -> io.event("(" + why + "; log in again to follow the robot)"));
    }

    /** One event of the server's stream; a kind this console does not know (a newer server's) is shown as text. */
    private void streamed(JsonNode e) {
        kbh.util.EventKind kind;
        try {
            kind = kbh.util.EventKind.of(e.path("kind").asText());
        } catch (IllegalArgumentException unknown) {
            io.event("[" + e.path("clock").asText() + "] " + e.path("text").asText());
            return;
        }
        printStreamed(new Timeline.Event(Math.round(e.path("t").asDouble() * 1000), kind, e.path("text").asText(),
                e.path("request").asLong()));
    }

    @Override
    protected Map<String, String> people() {
        return people;
    }

    @Override
    protected List<Place> placeList() {
        return places;
    }

    @Override
    protected RequestLine requestLine() {
        return line;
    }

    @Override
    protected void request(List<String> a) {
        if (line == null) {
            io.println("log in first: the server's form comes with the log-in");
            return;
        }
        RequestLine.Read read = line.read(a, user);
        if (read.error() != null) {
            io.println(read.error());
            return;
        }
        // The words as typed: the server's door reads them, as it reads every front-end's.
        RequestLine.Filled f = read.filled();
        ObjectNode body = RobotClient.object();
        f.slots().forEach((slot, word) -> {
            if (!slot.equals("category")) {
                body.put(slot, word);
            }
        });
        if (f.slots().containsKey("category")) {
            body.putObject("item").put("category", f.slots().get("category"))
                    .put("confidential", f.flag("confidential")).put("urgent", f.flag("urgent"));
        }
        JsonNode r = server.post("/api/requests", body);
        JsonNode item = r.path("item");
        // A fleet's server says which robot took it (none while it waits for one that may).
        String robot = !fleet() ? "" : r.hasNonNull("robot") ? " (" + r.get("robot").asText() + ")"
                : " (it waits for a robot that may take it)";
        io.println("request " + r.get("id").asText() + " accepted" + robot + ": " + RequestLine.accepted(
                new kbh.supervisor.Request(
                r.get("id").asLong(), r.get("service").asText(), r.path("requested_by").asText(),
                r.get("requested_for").asText(), r.path("from").asText(null), r.path("to").asText(null),
                item.isObject() ? new kbh.supervisor.Request.Item(item.path("category").asText(),
                        item.path("confidential").asBoolean(), item.path("urgent").asBoolean()) : null))
                + RequestLine.next(rounds, server.get("/api/robot").path("service_started").asBoolean()));
    }

    @Override
    protected void schedule() {
        command("schedule");
    }

    @Override
    protected void reschedule() {
        command("reschedule");
    }

    @Override
    protected void start() {
        command("start");
    }

    private void command(String name) {
        JsonNode r = server.post("/api/robot/" + name, null);
        if (!r.path("done").asBoolean()) {
            io.println(r.path("message").asText());
        }
    }

    @Override
    protected EmergencyBrake emergencyBrake() {
        return new EmergencyBrake() {
            @Override
            public java.util.concurrent.CompletableFuture<Boolean> brake(String reason) {
                return java.util.concurrent.CompletableFuture.completedFuture(
                        server.post(reason.startsWith("Stop Service") ? "/api/robot/stop" : "/api/robot/brake", null)
                                .path("done").asBoolean());
            }

            @Override
            public java.util.concurrent.CompletableFuture<Boolean> release(String reason) {
                return java.util.concurrent.CompletableFuture.completedFuture(
                        server.post("/api/robot/release", null).path("done").asBoolean());
            }
        };
    }

    /** brake ROBOT and release ROBOT, on a fleet's server: that robot alone (the server's sentence says what). */
    @Override
    protected void robotCommand(String command, List<String> args) {
        String reason = String.join(" ", args.subList(1, args.size()));
        if (!reason.isEmpty()) {
            io.println("the server records who braked, not why: '" + kbh.util.Printable.inLine(reason) + "' is not"
                    + " sent");
        }
        try {
            io.println(server.post("/api/robots/" + java.net.URLEncoder.encode(args.get(0),
                    java.nio.charset.StandardCharsets.UTF_8) + "/" + command, null).path("message").asText());
        } catch (RemoteException e) {
            io.println(e.getMessage()); // the server's sentence: no such robot, or the access policy's refusal
        }
    }

    /** @return the server's robots: one, or every robot of a fleet (none before the log-in) */
    private JsonNode robots() {
        return user == null ? RobotClient.array() : server.get("/api/robots");
    }

    private boolean fleet() {
        return robots().size() > 1;
    }

    @Override
    protected void cancel(long id) {
        server.post("/api/requests/" + id + "/cancel", null); // the event stream says it
    }

    @Override
    protected void received(long id) {
        server.post("/api/requests/" + id + "/received", null); // the event stream says it
    }

    @Override
    protected void why(Long requestId) {
        JsonNode why = server.get("/api/why");
        List<String> lines = new ArrayList<>();
        why.path("lines").forEach(l -> lines.add(l.asText()));
        if (lines.isEmpty()) {
            io.println("nothing is planned: no outstanding requests");
        }
        List<String> shown = new ArrayList<>();
        if (requestId == null) {
            shown.addAll(lines);
        } else {
            // The server's lines about the request, as the setting matches them (the office's name the receiver):
            // the same lines the local console and the web panel show.
            for (JsonNode a : why.path("about")) {
                if (a.path("request").asLong() == requestId) {
                    a.path("lines").forEach(l -> shown.add(l.asText()));
                }
            }
        }
        if (requestId != null && shown.isEmpty() && !lines.isEmpty()) {
            io.println("the plan's explanation has no line about request " + requestId + "; why shows it all");
        }
        shown.forEach(l -> io.println("  " + l));
    }

    @Override
    protected List<String> statusLines() {
        JsonNode r = robot();
        List<String> out = new ArrayList<>();
        out.add("[" + r.path("clock").asText() + "] state " + r.path("state").asText()
                + (r.path("service_started").asBoolean() ? "" : " (service not started)") + "; robot at ("
                + String.format(Locale.ROOT, "%.1f, %.1f", r.path("x").asDouble(), r.path("y").asDouble()) + ")"
                + (user == null ? "" : "; logged in: " + user + " at " + server.base()));
        out.add("  doing: " + progress());
        if (user == null) {
            return out;
        }
        JsonNode all = robots();
        if (all.size() > 1) {
            for (JsonNode each : all) {
                out.add("  " + each.path("name").asText() + ": state " + each.path("state").asText() + "; at ("
                        + String.format(Locale.ROOT, "%.1f, %.1f", each.path("x").asDouble(), each.path("y")
                                .asDouble()) + "); doing: " + each.path("activity").asText(""));
            }
        }
        try {
            out.add("  plan: " + server.get("/api/plan").path("summary").asText());
        } catch (RemoteException e) {
            // the access policy shows this user no plan: the requests below are what they may see
        }
        for (JsonNode q : server.get("/api/requests")) {
            out.add("  request " + q.get("id").asText() + " (" + q.get("requested_by").asText() + ": "
                    + q.get("service").asText() + " for " + q.get("requested_for").asText()
                    + (q.hasNonNull("from") ? ", " + q.get("from").asText() + " -> " + q.get("to").asText() : "")
                    + "): " + q.get("state").asText().replace('_', ' ')
                    + (q.hasNonNull("reason") ? " (" + q.get("reason").asText() + ")" : "")
                    + (q.hasNonNull("robot") ? ", " + q.get("robot").asText() : ""));
        }
        return out;
    }

    private JsonNode robot() {
        if (user == null) {
            return robot == null ? RobotClient.object() : robot;
        }
        robot = server.get("/api/robot");
        return robot;
    }

    @Override
    protected String progress() {
        JsonNode all = robots();
        if (all.size() > 1) {
            List<String> each = new ArrayList<>();
            all.forEach(x -> each.add(x.path("name").asText() + (x.path("state").asText().equals("BRAKED")
                    ? " BRAKED" : "") + " " + x.path("activity").asText("")));
            return String.join("; ", each);
        }
        JsonNode r = robot();
        String doing = r.path("activity").asText("");
        return r.path("state").asText().equals("BRAKED") ? "BRAKED (say release): " + doing : doing;
    }

    private void printStreamed(Timeline.Event e) {
        // A request refused at intake is answered to whoever asked, in the door's sentence (the reply of POST
        // /api/requests): said once, not again when its event comes down the stream.
        if (!(e.kind() == kbh.util.EventKind.REFUSED && e.text().startsWith("Request " + e.requestId() + " refused: "))) {
            printEvent(e);
        }
        if (e.kind().endsTheRequest() && e.requestId() != 0) {
            synchronized (endsShown) {
                endsShown.add(e.requestId());
                endsShown.notifyAll();
            }
        }
    }

    /**
     * Waits (a few seconds at most) until the stream has shown how each of the given requests ended: the
     * list of requests says "completed" a moment before the event reaches this panel, and a wait that
     * returned first would leave its last event unprinted.
     */
    private void awaitEndsShown(Set<Long> ids) {
        long deadline = System.currentTimeMillis() + STREAM_LAG_MS;
        synchronized (endsShown) {
            while (!endsShown.containsAll(ids) && System.currentTimeMillis() < deadline) {
                try {
                    endsShown.wait(Math.max(1, deadline - System.currentTimeMillis()));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return;
                }
            }
        }
    }

    /** @return the ids of the requests this user may see that are still to be served */
    private Set<Long> openIds() {
        Set<Long> ids = new java.util.HashSet<>();
        for (JsonNode q : server.get("/api/requests")) {
            if (OPEN.contains(q.get("state").asText())) {
                ids.add(q.get("id").asLong());
            }
        }
        return ids;
    }

    @Override
    protected void waitFor(List<String> a) {
        if (user == null) {
            io.println("log in first: wait follows the robot through the server");
            return;
        }
        if (a.size() > 1 || (a.size() == 1 && (number(a.get(0)) == null || number(a.get(0)) <= 0))) {
            io.println("wait takes nothing or a positive number of simulated seconds: wait, or wait 30");
            return;
        }
        double until = a.size() == 1 ? simSeconds() + number(a.get(0)) : Double.NaN;
        Set<Long> waitedOn = a.isEmpty() ? openIds() : Set.of();
        while (a.size() == 1 ? simSeconds() < until : open() > 0) {
            if (a.isEmpty() && robot.path("state").asText().equals("BRAKED")) {
                io.println("the robot is braked, so it would wait for ever: say release first");
                return;
            }
            try {
                Thread.sleep(POLL_MS);
            } catch (InterruptedException e) {
                io.println("[" + clock() + "] wait stopped; the robot carries on");
                return;
            }
        }
        awaitEndsShown(waitedOn);
        io.println("[" + clock() + "] " + (a.size() == 1 ? "waited " + a.get(0) + " s"
                : "none of the requests you may see is outstanding"));
    }

    /** @return how many of the requests this user may see are still to be served */
    private long open() {
        robot();
        return openIds().size();
    }

    @Override
    protected double simSeconds() {
        JsonNode r = robot;
        return r == null ? 0 : r.path("t").asDouble();
    }

    @Override
    protected String leftUndone() {
        long left;
        try {
            left = user == null ? 0 : open();
        } catch (RemoteException e) {
            return null; // the server has gone: it says nothing more
        }
        return left == 0 ? null : "the server keeps your " + left + " outstanding request(s); the robot serves them"
                + " without this console";
    }

    @Override
    protected void activate() {
        // The robot runs in the server.
    }

    @Override
    protected void shutdown() {
        closeStream();
        server.logout();
    }

    private void closeStream() {
        if (stream != null) {
            try {
                stream.close();
            } catch (Exception e) {
                // closing a stream the server may have ended already
            }
            stream = null;
        }
    }
}
