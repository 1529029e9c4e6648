package kbh.server;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.exc.InvalidFormatException;
import com.fasterxml.jackson.databind.exc.MismatchedInputException;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import io.javalin.Javalin;
import io.javalin.http.Context;
import io.javalin.http.HttpResponseException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Map;
import kbh.server.auth.Accounts;
import kbh.server.store.StoreException;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * {@code kbh serve}'s HTTP API (docs/openapi.yaml): JSON in and out, a bearer
 * token from POST /api/login on every other call, the timeline as
 * Server-Sent Events. Each handler reads its input, asks the robot control
 * unit and writes its answer; every failure is one JSON sentence with its
 * status code and changes nothing.
 */
public final class KbhServer implements AutoCloseable {
    /** The largest request body taken, in bytes: a request form is a few hundred. */
    public static final int MAX_BODY = 16 * 1024;
    private static final Logger LOG = LoggerFactory.getLogger(KbhServer.class);

    private final RobotControlUnit unit;
    private final UserAdmin users;
    private final FactsAdmin facts;
    private final Javalin app;
    /** The brake's own path, ahead of everything else. */
    private final BrakeLane brake;
    private final HttpHardening hardening = new HttpHardening();

    /**
     * @param unit the robot control unit, started
     * @param users the accounts' administration (a manager's API)
     * @param facts the stored person/user/room facts (a manager's API)
     */
    public KbhServer(RobotControlUnit unit, UserAdmin users, FactsAdmin facts) {
        this.unit = unit;
        this.users = users;
        this.facts = facts;
        this.brake = new BrakeLane((token, robot) -> robot == null ? unit.command(unit.session(token), "brake")
                : unit.command(unit.session(token), "brake", robot));
        FrontDoor front = new FrontDoor(brake);
        this.app = Javalin.create(config -> {
            // Jetty's own handler first: the brake's lane, bodies read without a thread, a limit on busy handlers.
            config.jetty.modifyServer(server -> server.setHandler(front));
            config.startup.showJavalinBanner = false;
            config.startup.showOldJavalinVersionWarning = false;
            config.http.maxRequestSize = MAX_BODY;
            config.jsonMapper(new io.javalin.json.JavalinJackson(ApiJson.MAPPER, false));
            // The web HRI panel: static files from the jar, no build step at run time.
            config.staticFiles.add("/web", io.javalin.http.staticfiles.Location.CLASSPATH);
            config.routes.exception(ApiException.class, (e, ctx) -> error(ctx, e.status(), e.getMessage(), e.rule()));
            config.routes.exception(JsonProcessingException.class, (e, ctx) -> error(ctx, 400, jsonError(e), null));
            config.routes.exception(HttpResponseException.class, (e, ctx) -> javalinError(ctx, e));
            config.routes.exception(StoreException.class, (e, ctx) -> {
                LOG.error("{} {}: {}", ctx.method(), ctx.path(), e.getMessage());
                error(ctx, 503, e.sentence() + "; this call was not carried out, the robot is safe; GET /api/health"
                        + " says when the data folder takes writes again", null);
            });
            config.routes.exception(Exception.class, (e, ctx) -> {
                if (clientGone(e)) { // a body cut off by a client that went away: nobody reads an answer
                    LOG.debug("{} {}: the client went away ({})", ctx.method(), ctx.path(), e.toString());
                    error(ctx, 400, "the body ended before its Content-Length", null);
                    return;
                }
                LOG.error("{} {} failed: {}", ctx.method(), ctx.path(), kbh.util.Failures.describe(e));
                LOG.debug("{} {} failed", ctx.method(), ctx.path(), e);
                error(ctx, 500, "the server could not do this (" + e.getClass().getSimpleName() + "); the robot is"
                        + " safe and nothing was changed; the server's log has the details", null);
            });
            config.routes.error(404, ctx -> {
                if (ctx.result() == null || ctx.result().isEmpty()) {
                    error(ctx, 404, noEndpoint(ctx), null);
                }
            });
            hardening.install(config);
            routes(config.routes);
        });
    }

    private void routes(io.javalin.config.RoutesConfig r) {
        r.get("/api/health", ctx -> {
            // "ok" only while the data folder takes writes: a server that cannot commit a request is not well.
            String store = unit.storeProblem();
            if (store != null) {
                throw new ApiException(503, store + ": no request is taken until it takes writes again; the brake"
                        + " still works");
            }
            ctx.json(Map.of("status", "ok", "store", "ok", "setting", unit.supervisor().setting().name(), "title",
                    unit.supervisor().setting().title(), "contract", unit.supervisor().setting().contract(),
                    "replanning", unit.supervisor().plansRounds() ? "round" : "task_boundary",
                    "replaying", unit.replaying()));
        });
        r.post("/api/login", ctx -> {
            // A web page may post text/plain to any site without asking; JSON it may not: no cross-site guesses.
            String type = ctx.contentType();
            if (type == null || !type.toLowerCase(java.util.Locale.ROOT).startsWith("application/json")) {
                throw new ApiException(415, "a log-in is JSON: send Content-Type: application/json");
            }
            ctx.json(unit.login(body(ctx, Views.LoginBody.class)));
        });
        r.post("/api/logout", ctx -> {
            unit.logout(session(ctx));
            ctx.status(204);
        });
        r.get("/api/me", ctx -> ctx.json(unit.me(session(ctx))));
        r.post("/api/requests", ctx -> {
            Accounts.Session s = session(ctx);
            // No check of its own: the one door says what a form lacks, as it does for every front-end.
            Views.NewRequest n = body(ctx, Views.NewRequest.class);
            RobotControlUnit.Submitted done = unit.submit(s, n, ctx.header("Idempotency-Key"));
            if (done.again()) {
                ctx.header("Idempotent-Replayed", "true"); // the request of the earlier post with this key
            }
            ctx.status(201).json(done.request());
        });
        r.get("/api/requests", ctx -> ctx.json(unit.requests(session(ctx))));
        r.post("/api/requests/{id}/cancel", ctx -> ctx.json(unit.cancel(session(ctx), id(ctx))));
        r.post("/api/requests/{id}/received", ctx -> ctx.json(unit.received(session(ctx), id(ctx))));
        r.get("/api/plan", ctx -> ctx.json(unit.plan(session(ctx))));
        r.get("/api/why", ctx -> ctx.json(unit.why(session(ctx))));
        r.get("/api/robot", ctx -> ctx.json(unit.robot(session(ctx))));
        r.get("/api/robots", ctx -> ctx.json(unit.robots(session(ctx))));
        // One robot of a fleet (/api/robot/brake is every robot); its brake is taken by the brake's lane first.
        r.post("/api/robots/{name}/brake", ctx -> ctx.json(unit.command(session(ctx), "brake", ctx.pathParam("name"))));
        r.post("/api/robots/{name}/release", ctx -> ctx.json(unit.command(session(ctx), "release",
                ctx.pathParam("name"))));
        for (String command : List.of("schedule", "reschedule", "start", "stop", "release")) {
            r.post("/api/robot/" + command, ctx -> ctx.json(unit.command(session(ctx), command)));
        }
        // The FrontDoor serves the brake on its own lane before Javalin sees the request; this route is there so
        // that another method on the brake's path is a 405 naming POST, as on every other path.
        r.post(BrakeLane.PATH, ctx -> ctx.json(unit.command(session(ctx), "brake")));
        r.get("/api/people", ctx -> ctx.json(unit.people(session(ctx))));
        r.get("/api/places", ctx -> {
            session(ctx);
            ctx.json(unit.places());
        });
        r.get("/api/services", ctx -> ctx.json(unit.services(session(ctx))));
        r.get("/api/form", ctx -> {
            session(ctx);
            ctx.json(unit.form());
        });
        r.get("/api/world", ctx -> {
            session(ctx);
            ctx.json(unit.world());
        });
        r.get("/api/audit", ctx -> ctx.json(unit.audit(session(ctx), boundedInt(ctx, "last", 100, 1, 10_000))));
        users.routes(r, this::session, this::body);
        facts.routes(r, this::session, this::body, unit);
        // An EventSource cannot send headers: the token may come as ?token=.
        r.before("/api/events", ctx -> {
            ctx.attribute("session", session(ctx));
            String accept = ctx.header("Accept");
            if (accept == null || !accept.contains("text/event-stream")) {
                throw new ApiException(406, "the event stream is text/event-stream: send Accept: text/event-stream"
                        + " (a browser's EventSource does)");
            }
        });
        r.sse("/api/events", client -> {
            Accounts.Session s = client.ctx().attribute("session");
            unit.events().connect(client, s, since(client.ctx()), "1".equals(client.ctx().queryParam("pose")));
        });
    }

    /** Adds DNS names of this machine that clients may use in their Host header (kbh serve --allow-host). */
    public KbhServer allowHosts(java.util.Collection<String> names) {
        names.forEach(hardening::allow);
        return this;
    }

    /** Starts listening. */
    public KbhServer start(String host, int port) {
        hardening.allow(host); // the name it was told to listen on is its own
        app.start(host, port);
        return this;
    }

    /** @return every endpoint the server answers, as "GET /api/plan" (what docs/openapi.yaml must list) */
    public List<String> routes() {
        List<String> out = new java.util.ArrayList<>();
        for (io.javalin.router.ParsedEndpoint p : app.unsafe.internalRouter.allHttpHandlers()) {
            String method = p.endpoint.method.name();
            if (p.endpoint.method.isHttpMethod() && !method.equals("HEAD")) {
                out.add(method + " " + p.endpoint.path);
            }
        }
        return out;
    }

    /** @return the port listened on (the free one chosen when 0 was asked) */
    public int port() {
        return app.port();
    }

    @Override
    public void close() {
        app.stop();
        brake.close();
    }

    // ---- reading requests

    private Accounts.Session session(Context ctx) {
        String h = ctx.header("Authorization");
        String token = null;
        if (h != null && h.regionMatches(true, 0, "Bearer ", 0, 7)) {
            token = h.substring(7).trim();
        } else if (ctx.path().equals("/api/events")) {
            token = ctx.queryParam("token");
        }
        return unit.session(token);
    }

    private <T> T body(Context ctx, Class<T> type) throws JsonProcessingException {
        byte[] raw = ctx.bodyAsBytes();
        if (raw.length > MAX_BODY) {
            throw new ApiException(413, "the body is larger than " + MAX_BODY + " bytes");
        }
        if (raw.length == 0) {
            throw new ApiException(400, "the body is empty: send a JSON object");
        }
        T value = ApiJson.MAPPER.readValue(new String(raw, StandardCharsets.UTF_8), type);
        if (value == null) {
            throw new ApiException(400, "the body is null: send a JSON object");
        }
        return value;
    }

    private static long id(Context ctx) {
        String raw = ctx.pathParam("id");
        try {
            long id = Long.parseLong(raw);
            if (id > 0) {
                return id;
            }
        } catch (NumberFormatException e) {
            // said below
        }
        throw new ApiException(400, "a request id is a whole number from 1, not '" + raw + "'");
    }

    private static long since(Context ctx) {
        String raw = ctx.queryParam("since");
        String last = ctx.header("Last-Event-ID");
        String v = last != null ? last : raw;
        if (v == null) {
            return 0;
        }
        try {
            return Math.max(-1, Long.parseLong(v.trim()));
        } catch (NumberFormatException e) {
            return 0;
        }
    }

    private static int boundedInt(Context ctx, String name, int dflt, int min, int max) {
        String raw = ctx.queryParam(name);
        if (raw == null) {
            return dflt;
        }
        try {
            int v = Integer.parseInt(raw.trim());
            if (v >= min && v <= max) {
                return v;
            }
        } catch (NumberFormatException e) {
            // said below
        }
        throw new ApiException(400, name + " must be a whole number from " + min + " to " + max + ", not '" + raw + "'");
    }

    private static String jsonError(JsonProcessingException e) {
        if (e instanceof UnrecognizedPropertyException u) {
            return "unknown field '" + u.getPropertyName() + "'";
        }
        if (e instanceof InvalidFormatException || e instanceof MismatchedInputException) {
            MismatchedInputException m = (MismatchedInputException) e;
            String field = m.getPath().isEmpty() ? null : m.getPath().get(m.getPath().size() - 1).getFieldName();
            return field == null ? "the body must be a JSON object" : "the field '" + field + "' has the wrong type";
        }
        // Jackson's own text names its classes and features: the person gets where and what, in words.
        com.fasterxml.jackson.core.JsonLocation at = e.getLocation();
        String where = at == null || at.getLineNr() < 1 ? ""
                : " at line " + at.getLineNr() + ", column " + at.getColumnNr();
        if (e instanceof com.fasterxml.jackson.core.JsonParseException p && p.getOriginalMessage() != null
                && p.getOriginalMessage().startsWith("Duplicate field '")) {
            String field = p.getOriginalMessage().replaceFirst("^Duplicate field '(.*)'$", "$1");
            return "the field '" + kbh.util.Printable.inLine(field) + "' is given twice" + where
                    + ": send each field once";
        }
        if (e instanceof com.fasterxml.jackson.core.io.JsonEOFException) {
            return "the body is not valid JSON: it ends before its object is closed (a '}' or '\"' is missing)";
        }
        return "the body is not valid JSON" + where + ": send one JSON object of the fields, names and texts in"
                + " double quotes";
    }

    /** Javalin's own refusals (no such endpoint, wrong method, too large) in the API's words, not Javalin's. */
    private static void javalinError(Context ctx, HttpResponseException e) {
        switch (e.getStatus()) {
            case 404 -> error(ctx, 404, noEndpoint(ctx), null);
            case 405 -> {
                String allowed = e.getDetails().getOrDefault("availableMethods", "").replaceAll("[\\[\\]\\s]", "");
                ctx.header("Allow", allowed);
                error(ctx, 405, ctx.method() + " is not allowed on " + ctx.path() + (allowed.isEmpty() ? ""
                        : "; it takes " + allowed.replace(",", ", ")), null);
            }
            default -> error(ctx, e.getStatus(), HttpHardening.sentence(e.getStatus()), null);
        }
    }

    private static String noEndpoint(Context ctx) {
        return "no such endpoint: " + ctx.method() + " " + kbh.util.Printable.inLine(ctx.path())
                + " (docs/openapi.yaml lists them)";
    }

    /** @return true when reading the request failed because its client went away mid-body */
    private static boolean clientGone(Throwable e) {
        for (Throwable c = e; c != null; c = c.getCause()) {
            if (c instanceof java.io.IOException && !(c instanceof JsonProcessingException)) {
                return true;
            }
        }
        return false;
    }

    private static void error(Context ctx, int status, String message, String rule) {
        ctx.status(status).json(new Views.ErrorView(message, rule));
    }
}
