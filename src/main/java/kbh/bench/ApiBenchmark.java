package kbh.bench;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.HttpTimeoutException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.UUID;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import kbh.util.KbhHome;

/**
 * {@code kbh bench api}: the HTTP API of {@code kbh serve} from outside, as HRI panels see it. The real server is
 * started as a child process ({@code java -jar kbh.jar serve --port 0 --data FRESH --speed 1}) and driven with the
 * JDK's HttpClient:
 * <ol>
 * <li>throughput: N clients (logged in separately; the hospital Policy-Base knows two staff, n01 and d01, so each is
 * logged in several times) post hospital requests back to back; accepted per second, per-request latency, and how
 * both change as the plan grows (every accepted request is planned together with all outstanding ones, on the one
 * planner thread);</li>
 * <li>latency: in a second fresh server with the service started, one request at a time, from before its POST to
 * its "plan" event ("Service rescheduled: ...") on the event stream.</li>
 * </ol>
 * Every wait is bounded; the child servers are stopped at the end, also on failure.
 */
public final class ApiBenchmark {
    /** Bound of one HTTP call. */
    static final java.time.Duration CALL_TIMEOUT = java.time.Duration.ofSeconds(30);
    /** Bound of a server's start, until it says it listens (SWI-Prolog loads the Policy-Base first). */
    static final long START_SECONDS = 90;
    /** Bound of a server's orderly stop after SIGTERM, before it is killed. */
    static final long STOP_SECONDS = 10;
    /** Bound of the wait for one plan event. */
    static final long EVENT_SECONDS = 15;

    private static final Pattern PORT = Pattern.compile("listening on port (\\d+)");
    private static final Pattern SECRET = Pattern.compile("the one-time secret (\\S+)");
    private static final String[] STAFF = {"n01", "d01"};
    /** The hospital's patients and their wards (src/main/prolog/hospital/user_facts.P). */
    private static final String[][] PATIENTS = {{"p01", "intensiveCareUnit"}, {"p02", "femaleWard"},
        {"p03", "vipCabin"}, {"p04", "maleWard"}, {"p05", "femaleWard"}};

    /**
     * What to measure.
     *
     * @param clients concurrent clients of the throughput run
     * @param requestsPerClient requests each client posts in the measured part
     * @param warmup requests posted (by all clients together) before it
     * @param latencySamples requests timed from POST to their plan event
     * @param latencyWarmup requests posted on the event stream first, not timed
     * @param phaseSeconds the throughput run's measured part stops posting after this long
     */
    public record Settings(int clients, int requestsPerClient, int warmup, int latencySamples, int latencyWarmup,
            double phaseSeconds) {
    }

    /** One POST /api/requests of the throughput run. */
    record Call(int client, int seq, long startNs, long endNs, int status, long id, String error) {
        double ms() {
            return (endNs - startNs) / 1e6;
        }
    }

    /**
     * The throughput run.
     *
     * @param planBefore outstanding requests when the measured part began (the warm-up's)
     * @param statuses answers by HTTP status (-1: no answer within the call timeout or an I/O failure)
     * @param errors the first few answers other than 201, as the server gave them
     * @param deciles accepted per second in each tenth of the accepted requests, by completion
     * @param distinctIds distinct request ids among the 201s, warm-up included (-1: not counted)
     * @param planned requests in the plan in force at the end, from GET /api/plan (-1: not asked, or refused)
     */
    public record Throughput(int clients, int warmupPosted, int planBefore, int attempted, int accepted,
            Map<Integer, Integer> statuses, List<String> errors, double wallSeconds, double acceptedPerSecond,
            double firstTenthPerSecond, double lastTenthPerSecond, double[] deciles, double p50Ms, double p95Ms,
            double maxMs, double firstTenthP50Ms, double lastTenthP50Ms, boolean stoppedAtTimeLimit,
            int distinctIds, int planned) {
        /** @return accepted requests outstanding when it ended */
        public int planAfter() {
            return planBefore + accepted;
        }
    }

    /**
     * The latency run.
     *
     * @param missed requests accepted whose plan event did not come within the bound
     * @param refused requests not accepted (not timed)
     */
    public record Latency(int samples, int timed, int missed, int refused, double medianMs, double p95Ms,
            double minMs, double maxMs, double postMedianMs, List<String> errors) {
    }

    /** Both runs. */
    public record Result(Throughput throughput, Latency latency, double wallSeconds) {
        /** @return what went wrong (non-201s, missed events, a run cut short), or an empty list */
        public List<String> problems() {
            List<String> p = new ArrayList<>();
            if (throughput.accepted() < throughput.attempted()) {
                p.add((throughput.attempted() - throughput.accepted()) + " of " + throughput.attempted()
                        + " throughput requests were not accepted (statuses " + throughput.statuses() + ")");
            }
            if (throughput.distinctIds() >= 0 && throughput.distinctIds() != throughput.planAfter()) {
                p.add(throughput.planAfter() + " requests were accepted but only " + throughput.distinctIds()
                        + " distinct ids were given");
            }
            if (throughput.planned() >= 0 && throughput.planned() != throughput.planAfter()) {
                p.add(throughput.planAfter() + " requests were accepted but the plan in force holds "
                        + throughput.planned());
            }
            if (throughput.stoppedAtTimeLimit()) {
                p.add("the throughput run stopped posting at its time limit");
            }
            if (latency.missed() > 0) {
                p.add(latency.missed() + " of the latency run's accepted requests got no plan event within "
                        + EVENT_SECONDS + " s");
            }
            if (latency.refused() > 0) {
                p.add(latency.refused() + " of the latency run's requests were not accepted");
            }
            return p;
        }
    }

    /** The benchmark could not run or was cut short; the message says why, with the server's stderr. */
    public static final class Failure extends RuntimeException {
        private final boolean environment;

        Failure(String message, boolean environment) {
            super(message);
            this.environment = environment;
        }

        /** @return true when the environment lacks something (no jar, no server), not when the server misbehaved */
        public boolean environment() {
            return environment;
        }
    }

    private final Settings settings;
    private final PrintWriter progress;
    private final Path jar;
    private final ObjectMapper json = new ObjectMapper();
    private final HttpClient http = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1)
            .connectTimeout(java.time.Duration.ofSeconds(10)).build();
    private final List<Server> servers = new CopyOnWriteArrayList<>();

    /**
     * @param progress where the run says what it does (one line a step)
     * @throws Failure when this code does not run from a jar (the server is started from it)
     */
    public ApiBenchmark(Settings settings, PrintWriter progress) {
        this.settings = settings;
        this.progress = progress;
        this.jar = runningJar();
    }

    /** @return the jar this class was loaded from */
    static Path runningJar() {
        Path p;
        try {
            p = Path.of(ApiBenchmark.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        } catch (URISyntaxException | SecurityException | NullPointerException e) {
            throw new Failure("kbh bench api cannot tell where it runs from (" + e + "); it starts the server as"
                    + " java -jar kbh.jar serve: run it as java -jar target/kbh.jar bench api", true);
        }
        if (!Files.isRegularFile(p) || !p.getFileName().toString().endsWith(".jar")) {
            throw new Failure("kbh bench api starts the server as java -jar kbh.jar serve, but it runs from " + p
                    + ", which is not a jar: build it (mvn -Dmaven.test.skip=true package) and run"
                    + " java -jar target/kbh.jar bench api", true);
        }
        return p;
    }

    /** Runs both measurements; the child servers are stopped before it returns or throws. */
    public Result run() throws IOException, InterruptedException {
        long t0 = System.nanoTime();
        Thread hook = new Thread(this::stopAll, "kbh-bench-api-stop");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            Throughput t;
            try (Server s = start("throughput")) {
                t = throughput(s);
            }
            Latency l;
            try (Server s = start("latency")) {
                l = latency(s);
            }
            Result r = new Result(t, l, (System.nanoTime() - t0) / 1e9);
            stopAll();
            servers.forEach(Server::delete);
            return r;
        } finally {
            stopAll();
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException e) {
                // already shutting down: the hook runs
            }
        }
    }

    // ---- the throughput run

    private Throughput throughput(Server s) throws IOException, InterruptedException {
        String manager = login(s, "manager", s.secret);
        Map<String, String> secrets = new LinkedHashMap<>();
        for (String u : STAFF) {
            String secret = "bench-" + UUID.randomUUID();
            HttpResponse<String> r = post(s, "/api/users", manager, Map.of("user", u, "secret", secret));
            s.expect(r, 201, "POST /api/users " + u);
            secrets.put(u, secret);
        }
        String[] tokens = new String[settings.clients()];
        for (int i = 0; i < tokens.length; i++) {
            String u = STAFF[i % STAFF.length];
            tokens[i] = login(s, u, secrets.get(u));
        }
        int perClientWarm = (settings.warmup() + tokens.length - 1) / tokens.length;
        progress.printf(Locale.ROOT, "bench api: %d clients logged in (%s, each several times); warm-up of %d x %d"
                + " requests%n", tokens.length, String.join(", ", STAFF), tokens.length, perClientWarm);
        progress.flush();
        List<Call> warm = perClientWarm == 0 ? List.of() : burst(s, tokens, perClientWarm, settings.phaseSeconds(), 0);
        int planBefore = (int) warm.stream().filter(c -> c.status() == 201).count();
        if (planBefore < warm.size()) {
            throw s.failure("the warm-up got answers other than 201: " + statuses(warm) + "; first: "
                    + firstErrors(warm));
        }
        progress.printf(Locale.ROOT, "bench api: %d clients x %d requests%n", tokens.length,
                settings.requestsPerClient());
        progress.flush();
        long start = System.nanoTime();
        List<Call> calls = burst(s, tokens, settings.requestsPerClient(), settings.phaseSeconds(), 1_000_000);
        long end = calls.stream().mapToLong(Call::endNs).max().orElse(start);
        Throughput t = summarize(tokens.length, warm.size(), planBefore, calls, start, end,
                calls.size() < tokens.length * settings.requestsPerClient());
        // Nothing lost: every 201 gave its own id, and the plan in force holds every outstanding request.
        long ids = Stream.concat(warm.stream(), calls.stream()).filter(c -> c.status() == 201).mapToLong(Call::id)
                .distinct().count();
        HttpResponse<String> plan = get(s, "/api/plan", tokens[0]);
        int planned = plan.statusCode() == 200 ? json.readTree(plan.body()).path("order").size() : -1;
        return new Throughput(t.clients(), t.warmupPosted(), t.planBefore(), t.attempted(), t.accepted(),
                t.statuses(), t.errors(), t.wallSeconds(), t.acceptedPerSecond(), t.firstTenthPerSecond(),
                t.lastTenthPerSecond(), t.deciles(), t.p50Ms(), t.p95Ms(), t.maxMs(), t.firstTenthP50Ms(),
                t.lastTenthP50Ms(), t.stoppedAtTimeLimit(), (int) ids, planned);
    }

    /** Each client posts {@code perClient} requests back to back; all start together. */
    private List<Call> burst(Server s, String[] tokens, int perClient, double limitSeconds, int seqBase)
            throws InterruptedException {
        ExecutorService pool = Executors.newFixedThreadPool(tokens.length, r -> {
            Thread t = new Thread(r, "bench-client");
            t.setDaemon(true);
            return t;
        });
        CountDownLatch go = new CountDownLatch(1);
        List<Future<List<Call>>> futures = new ArrayList<>();
        long[] deadline = new long[1];
        for (int c = 0; c < tokens.length; c++) {
            int client = c;
            futures.add(pool.submit(() -> {
                List<Call> mine = new ArrayList<>(perClient);
                go.await();
                for (int i = 0; i < perClient && System.nanoTime() < deadline[0]; i++) {
                    String[] patient = PATIENTS[(client + i) % PATIENTS.length];
                    mine.add(call(s, tokens[client], client, seqBase + i, patient));
                }
                return mine;
            }));
        }
        deadline[0] = System.nanoTime() + (long) (limitSeconds * 1e9);
        go.countDown();
        pool.shutdown();
        long bound = (long) Math.min(limitSeconds + CALL_TIMEOUT.toSeconds() + 10, 3600);
        if (!pool.awaitTermination(bound, TimeUnit.SECONDS)) {
            pool.shutdownNow();
            throw s.failure("the clients did not finish within " + bound + " s (a call hangs beyond its "
                    + CALL_TIMEOUT.toSeconds() + " s timeout?)");
        }
        List<Call> all = new ArrayList<>();
        for (Future<List<Call>> f : futures) {
            try {
                all.addAll(f.get());
            } catch (ExecutionException e) {
                throw s.failure("a client failed: " + e.getCause());
            }
        }
        return all;
    }

    private Call call(Server s, String token, int client, int seq, String[] patient) {
        Map<String, String> body = Map.of("service", "deliverMedicine", "for", patient[0], "from", "nursesRoom",
                "to", patient[1]);
        long t0 = System.nanoTime();
        try {
            HttpResponse<String> r = post(s, "/api/requests", token, body);
            long t1 = System.nanoTime();
            if (r.statusCode() == 201) {
                return new Call(client, seq, t0, t1, 201, json.readTree(r.body()).path("id").asLong(), null);
            }
            return new Call(client, seq, t0, t1, r.statusCode(), 0, r.statusCode() + " " + r.body());
        } catch (IOException e) {
            return new Call(client, seq, t0, System.nanoTime(), -1, 0, e.toString());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return new Call(client, seq, t0, System.nanoTime(), -1, 0, "interrupted");
        }
    }

    static Throughput summarize(int clients, int warmupPosted, int planBefore, List<Call> calls, long start,
            long end, boolean stopped) {
        List<Call> ok = calls.stream().filter(c -> c.status() == 201).sorted(Comparator.comparingLong(Call::endNs))
                .toList();
        int n = ok.size();
        double wall = Math.max(1e-9, (end - start) / 1e9);
        double[] deciles = new double[10];
        long prev = start;
        for (int d = 0; d < 10 && n >= 10; d++) {
            int last = (int) Math.round((d + 1) * n / 10.0) - 1;
            int first = (int) Math.round(d * n / 10.0);
            long at = ok.get(last).endNs();
            deciles[d] = (last - first + 1) / Math.max(1e-9, (at - prev) / 1e9);
            prev = at;
        }
        int tenth = Math.max(1, n / 10);
        double firstRate = n == 0 ? 0 : tenth / Math.max(1e-9, (ok.get(tenth - 1).endNs() - start) / 1e9);
        double lastRate = n == 0 ? 0 : tenth / Math.max(1e-9,
                (ok.get(n - 1).endNs() - (n > tenth ? ok.get(n - tenth - 1).endNs() : start)) / 1e9);
        List<Call> byStart = ok.stream().sorted(Comparator.comparingLong(Call::startNs)).toList();
        Sampler.Timing all = timing(ok);
        Sampler.Timing firstT = timing(byStart.subList(0, Math.min(tenth, n)));
        Sampler.Timing lastT = timing(byStart.subList(Math.max(0, n - tenth), n));
        double max = ok.stream().mapToDouble(Call::ms).max().orElse(Double.NaN);
        return new Throughput(clients, warmupPosted, planBefore, calls.size(), n, statuses(calls),
                firstErrors(calls), wall, n / wall, firstRate, lastRate, deciles, all.medianMs(), all.p95Ms(), max,
                firstT.medianMs(), lastT.medianMs(), stopped, -1, -1);
    }

    private static Sampler.Timing timing(List<Call> calls) {
        return calls.isEmpty() ? new Sampler.Timing(0, Double.NaN, Double.NaN)
                : Sampler.summarize(calls.stream().map(Call::ms).toList());
    }

    private static Map<Integer, Integer> statuses(List<Call> calls) {
        Map<Integer, Integer> m = new TreeMap<>();
        calls.forEach(c -> m.merge(c.status(), 1, Integer::sum));
        return m;
    }

    private static List<String> firstErrors(List<Call> calls) {
        return calls.stream().filter(c -> c.error() != null).map(Call::error).distinct().limit(5).toList();
    }

    // ---- the latency run

    private Latency latency(Server s) throws IOException, InterruptedException {
        String manager = login(s, "manager", s.secret);
        String secret = "bench-" + UUID.randomUUID();
        s.expect(post(s, "/api/users", manager, Map.of("user", STAFF[0], "secret", secret)), 201,
                "POST /api/users " + STAFF[0]);
        String token = login(s, STAFF[0], secret);
        HttpResponse<String> started = post(s, "/api/robot/start", token, null);
        s.expect(started, 200, "POST /api/robot/start");
        if (!json.readTree(started.body()).path("done").asBoolean()) {
            throw s.failure("POST /api/robot/start did not start the service: " + started.body());
        }
        Map<Long, CompletableFuture<Long>> planEvents = new ConcurrentHashMap<>();
        CountDownLatch connected = new CountDownLatch(1);
        HttpRequest sse = HttpRequest.newBuilder(s.uri("/api/events?token=" + token))
                .header("Accept", "text/event-stream").GET().build();
        HttpResponse<Stream<String>> stream;
        try {
            // No request timeout: it would cut the stream; the wait for the headers is bounded here.
            stream = http.sendAsync(sse, HttpResponse.BodyHandlers.ofLines()).get(10, TimeUnit.SECONDS);
        } catch (ExecutionException | TimeoutException e) {
            throw s.failure("GET /api/events did not answer within 10 s: " + e);
        }
        if (stream.statusCode() != 200) {
            stream.body().close();
            throw s.failure("GET /api/events answered " + stream.statusCode());
        }
        Thread reader = new Thread(() -> readEvents(stream.body(), planEvents, connected), "bench-events");
        reader.setDaemon(true);
        reader.start();
        try {
            if (!connected.await(10, TimeUnit.SECONDS)) {
                throw s.failure("the event stream sent nothing within 10 s of connecting (Content-Type "
                        + stream.headers().firstValue("Content-Type").orElse("none") + ")");
            }
            progress.printf(Locale.ROOT, "bench api: service started; %d + %d single requests, POST to plan"
                    + " event%n", settings.latencyWarmup(), settings.latencySamples());
            progress.flush();
            List<Double> ms = new ArrayList<>();
            List<Double> postMs = new ArrayList<>();
            List<String> errors = new ArrayList<>();
            int missed = 0;
            int refused = 0;
            for (int i = 0; i < settings.latencyWarmup() + settings.latencySamples(); i++) {
                boolean timed = i >= settings.latencyWarmup();
                String[] patient = PATIENTS[i % PATIENTS.length];
                long t0 = System.nanoTime();
                HttpResponse<String> r = post(s, "/api/requests", token, Map.of("service", "deliverMedicine",
                        "for", patient[0], "from", "nursesRoom", "to", patient[1]));
                long t1 = System.nanoTime();
                if (r.statusCode() != 201) {
                    refused++;
                    if (errors.size() < 5) {
                        errors.add(r.statusCode() + " " + r.body());
                    }
                    continue;
                }
                long id = json.readTree(r.body()).path("id").asLong();
                try {
                    long at = planEvents.computeIfAbsent(id, k -> new CompletableFuture<>())
                            .get(EVENT_SECONDS, TimeUnit.SECONDS);
                    if (timed) {
                        ms.add((at - t0) / 1e6);
                        postMs.add((t1 - t0) / 1e6);
                    }
                } catch (TimeoutException e) {
                    missed++;
                    if (errors.size() < 5) {
                        errors.add("no plan event for request " + id + " within " + EVENT_SECONDS + " s");
                    }
                    if (!reader.isAlive()) {
                        throw s.failure("the event stream ended after " + (i + 1) + " requests");
                    }
                } catch (ExecutionException e) {
                    throw s.failure("reading the event stream failed: " + e.getCause());
                }
            }
            Sampler.Timing t = ms.isEmpty() ? new Sampler.Timing(0, Double.NaN, Double.NaN) : Sampler.summarize(ms);
            Sampler.Timing p = postMs.isEmpty() ? new Sampler.Timing(0, Double.NaN, Double.NaN)
                    : Sampler.summarize(postMs);
            return new Latency(settings.latencySamples(), ms.size(), missed, refused, t.medianMs(), t.p95Ms(),
                    ms.stream().mapToDouble(Double::doubleValue).min().orElse(Double.NaN),
                    ms.stream().mapToDouble(Double::doubleValue).max().orElse(Double.NaN), p.medianMs(), errors);
        } finally {
            stream.body().close();
        }
    }

    /** The event stream's reader: notes when each plan event naming a request arrives. */
    private void readEvents(Stream<String> lines, Map<Long, CompletableFuture<Long>> planEvents,
            CountDownLatch connected) {
        try {
            Iterator<String> it = lines.iterator();
            while (it.hasNext()) {
                String line = it.next();
                long now = System.nanoTime();
                if (line.startsWith(":")) {
                    connected.countDown();
                } else if (line.startsWith("data:")) {
                    connected.countDown();
                    JsonNode e = json.readTree(line.substring(5).trim());
                    if ("plan".equals(e.path("kind").asText()) && e.has("request")) {
                        planEvents.computeIfAbsent(e.get("request").asLong(), k -> new CompletableFuture<>())
                                .complete(now);
                    }
                }
            }
        } catch (JsonProcessingException e) {
            planEvents.values().forEach(f -> f.completeExceptionally(e));
        } catch (UncheckedIOException | IllegalStateException e) {
            // the stream was closed: the run is over, or the server went away (the waits time out)
        }
    }

    // ---- HTTP

    private String login(Server s, String user, String secret) throws IOException, InterruptedException {
        HttpResponse<String> r = post(s, "/api/login", null, Map.of("user", user, "secret", secret));
        s.expect(r, 200, "POST /api/login " + user);
        return json.readTree(r.body()).path("token").asText();
    }

    private HttpResponse<String> get(Server s, String path, String token) throws IOException, InterruptedException {
        return http.send(HttpRequest.newBuilder(s.uri(path)).timeout(CALL_TIMEOUT)
                .header("Authorization", "Bearer " + token).GET().build(), HttpResponse.BodyHandlers.ofString());
    }

    private HttpResponse<String> post(Server s, String path, String token, Object body)
            throws IOException, InterruptedException {
        HttpRequest.Builder b = HttpRequest.newBuilder(s.uri(path)).timeout(CALL_TIMEOUT)
                .header("Content-Type", "application/json")
                .POST(body == null ? HttpRequest.BodyPublishers.noBody()
                        : HttpRequest.BodyPublishers.ofString(json.writeValueAsString(body)));
        if (token != null) {
            b.header("Authorization", "Bearer " + token);
        }
        try {
            return http.send(b.build(), HttpResponse.BodyHandlers.ofString());
        } catch (HttpTimeoutException e) {
            throw new HttpTimeoutException("POST " + path + " got no answer within " + CALL_TIMEOUT.toSeconds()
                    + " s");
        }
    }

    // ---- the child servers

    private Server start(String label) throws IOException, InterruptedException {
        Path data = Files.createTempDirectory("kbh-bench-api-" + label + "-");
        Path err = data.resolveSibling(data.getFileName() + ".stderr");
        List<String> cmd = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Dkbh.home=" + KbhHome.get(), "-jar", jar.toString(), "serve", "--port", "0", "--data",
                data.toString(), "--speed", "1");
        progress.printf(Locale.ROOT, "bench api: starting the %s server: %s%n", label, String.join(" ", cmd));
        progress.flush();
        Process p = new ProcessBuilder(cmd).redirectError(err.toFile()).start();
        Server s = new Server(label, p, data, err);
        servers.add(s);
        try {
            s.awaitListening();
        } catch (RuntimeException | InterruptedException e) {
            s.close();
            throw e;
        }
        return s;
    }

    private void stopAll() {
        for (Server s : servers) {
            s.close();
        }
    }

    /** A {@code kbh serve} child process. */
    private final class Server implements AutoCloseable {
        final String label;
        final Process process;
        final Path data;
        final Path stderr;
        final List<String> stdout = new CopyOnWriteArrayList<>();
        final CountDownLatch listening = new CountDownLatch(1);
        volatile int port;
        volatile String secret;
        private boolean closed;

        Server(String label, Process process, Path data, Path stderr) {
            this.label = label;
            this.process = process;
            this.data = data;
            this.stderr = stderr;
            Thread t = new Thread(this::readStdout, "bench-server-stdout");
            t.setDaemon(true);
            t.start();
        }

        private void readStdout() {
            try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(),
                    StandardCharsets.UTF_8))) {
                for (String line; (line = r.readLine()) != null; ) {
                    stdout.add(line);
                    Matcher m = SECRET.matcher(line);
                    if (m.find()) {
                        secret = m.group(1);
                    }
                    m = PORT.matcher(line);
                    if (m.find()) {
                        port = Integer.parseInt(m.group(1));
                        listening.countDown();
                    }
                }
            } catch (IOException e) {
                // the process ended
            } finally {
                listening.countDown();
            }
        }

        void awaitListening() throws InterruptedException {
            if (!listening.await(START_SECONDS, TimeUnit.SECONDS)) {
                throw failure("the " + label + " server did not say it listens within " + START_SECONDS + " s",
                        true);
            }
            if (port == 0) {
                process.waitFor(5, TimeUnit.SECONDS);
                throw failure("the " + label + " server ended before it listened"
                        + (process.isAlive() ? "" : " (exit code " + process.exitValue() + ")"), true);
            }
            if (secret == null) {
                throw failure("the " + label + " server showed no one-time secret for manager: is its data folder "
                        + data + " not fresh?", true);
            }
            progress.printf(Locale.ROOT, "bench api: the %s server listens on port %d (pid %d)%n", label, port,
                    process.pid());
            progress.flush();
        }

        URI uri(String path) {
            return URI.create("http://127.0.0.1:" + port + path);
        }

        void expect(HttpResponse<String> r, int status, String what) {
            if (r.statusCode() != status) {
                throw failure(what + " answered " + r.statusCode() + " (not " + status + "): " + r.body());
            }
        }

        Failure failure(String message) {
            return failure(message, false);
        }

        Failure failure(String message, boolean environment) {
            StringBuilder b = new StringBuilder(message);
            b.append(process.isAlive() ? "" : " [the " + label + " server has ended, exit code "
                    + process.exitValue() + "]");
            List<String> out = List.copyOf(stdout);
            if (!out.isEmpty()) {
                b.append("\n  the ").append(label).append(" server's stdout (last lines):");
                out.subList(Math.max(0, out.size() - 10), out.size()).forEach(l -> b.append("\n    ").append(l));
            }
            List<String> err = tail(stderr, 30);
            if (!err.isEmpty()) {
                b.append("\n  its stderr (").append(stderr).append(", last lines):");
                err.forEach(l -> b.append("\n    ").append(l));
            }
            return new Failure(b.toString(), environment);
        }

        /** Deletes the data folder and the stderr file (after a run that went well; a failed run keeps them). */
        void delete() {
            try (Stream<Path> files = Files.walk(data)) {
                for (Path f : files.sorted(Comparator.reverseOrder()).toList()) {
                    Files.deleteIfExists(f);
                }
                Files.deleteIfExists(stderr);
            } catch (IOException | UncheckedIOException e) {
                progress.println("bench api: could not delete " + data + ": " + e.getMessage());
            }
        }

        /** SIGTERM, then SIGKILL after {@link #STOP_SECONDS}; idempotent. */
        @Override
        public synchronized void close() {
            if (closed) {
                return;
            }
            closed = true;
            process.destroy();
            try {
                if (!process.waitFor(STOP_SECONDS, TimeUnit.SECONDS)) {
                    progress.printf(Locale.ROOT, "bench api: the %s server (pid %d) did not stop within %d s;"
                            + " killing it%n", label, process.pid(), STOP_SECONDS);
                    progress.flush();
                    process.descendants().forEach(ProcessHandle::destroyForcibly);
                    process.destroyForcibly();
                    process.waitFor(5, TimeUnit.SECONDS);
                }
            } catch (InterruptedException e) {
                process.destroyForcibly();
                Thread.currentThread().interrupt();
            }
        }
    }

    private static List<String> tail(Path file, int n) {
        try {
            List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
            return lines.subList(Math.max(0, lines.size() - n), lines.size());
        } catch (IOException | UncheckedIOException e) {
            return List.of();
        }
    }

    // ---- report

    /** @return the table printed at the end */
    public static String table(Settings s, Result r) {
        Throughput t = r.throughput();
        Latency l = r.latency();
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "%-58s %12s %s%n", "kbh serve API (hospital, --speed 1)", "value", "unit"));
        row(b, "throughput: clients", t.clients(), "");
        row(b, "throughput: warm-up requests (outstanding at start)", t.planBefore(), "requests");
        row(b, "throughput: requests posted", t.attempted(), "requests");
        row(b, "throughput: accepted (201)", t.accepted(), "requests");
        row(b, "throughput: outstanding at the end (all planned each time)", t.planAfter(), "requests");
        row(b, "throughput: distinct ids given / in GET /api/plan", t.distinctIds(), "requests");
        b.setLength(b.length() - System.lineSeparator().length() - " requests".length());
        b.append(String.format(Locale.ROOT, " / %d requests%n", t.planned()));
        row(b, "throughput: wall time", t.wallSeconds(), "s");
        row(b, "throughput: accepted per second, whole run", t.acceptedPerSecond(), "1/s");
        row(b, "throughput: accepted per second, first 10%", t.firstTenthPerSecond(), "1/s");
        row(b, "throughput: accepted per second, last 10%", t.lastTenthPerSecond(), "1/s");
        row(b, "throughput: per-request latency p50", t.p50Ms(), "ms");
        row(b, "throughput: per-request latency p95", t.p95Ms(), "ms");
        row(b, "throughput: per-request latency max", t.maxMs(), "ms");
        row(b, "throughput: latency p50, first 10% posted", t.firstTenthP50Ms(), "ms");
        row(b, "throughput: latency p50, last 10% posted", t.lastTenthP50Ms(), "ms");
        row(b, "latency: samples timed (after " + s.latencyWarmup() + " untimed)", l.timed(), "requests");
        row(b, "latency: POST to plan event, median", l.medianMs(), "ms");
        row(b, "latency: POST to plan event, p95", l.p95Ms(), "ms");
        row(b, "latency: POST to plan event, min", l.minMs(), "ms");
        row(b, "latency: POST to plan event, max", l.maxMs(), "ms");
        row(b, "latency: POST to its 201, median", l.postMedianMs(), "ms");
        row(b, "total wall time (both servers, start to stop)", r.wallSeconds(), "s");
        StringBuilder d = new StringBuilder("accepted per second by tenth of the run:");
        for (double x : t.deciles()) {
            d.append(String.format(Locale.ROOT, " %.1f", x));
        }
        b.append(d).append(System.lineSeparator());
        if (!t.statuses().isEmpty()) {
            b.append("throughput answers by status: ").append(t.statuses()).append(System.lineSeparator());
        }
        for (String e : t.errors()) {
            b.append("  throughput, not 201: ").append(e).append(System.lineSeparator());
        }
        for (String e : l.errors()) {
            b.append("  latency: ").append(e).append(System.lineSeparator());
        }
        return b.toString();
    }

    private static void row(StringBuilder b, String what, double v, String unit) {
        b.append(String.format(Locale.ROOT, v == Math.rint(v) && Math.abs(v) < 1e9 ? "%-58s %12.0f %s%n"
                : "%-58s %12.1f %s%n", what, v, unit));
    }

    /** Writes api.csv (metric,value,unit) into out. @return the file */
    public static Path writeCsv(Path out, Settings s, Result r) throws IOException {
        Throughput t = r.throughput();
        Latency l = r.latency();
        List<String> lines = new ArrayList<>();
        lines.add("metric,value,unit");
        csv(lines, "clients", t.clients(), "count");
        csv(lines, "requests_per_client", s.requestsPerClient(), "count");
        csv(lines, "warmup_requests", t.warmupPosted(), "count");
        csv(lines, "outstanding_at_start", t.planBefore(), "count");
        csv(lines, "requests_posted", t.attempted(), "count");
        csv(lines, "requests_accepted", t.accepted(), "count");
        csv(lines, "requests_not_accepted", t.attempted() - t.accepted(), "count");
        csv(lines, "outstanding_at_end", t.planAfter(), "count");
        csv(lines, "distinct_ids", t.distinctIds(), "count");
        csv(lines, "planned_at_end", t.planned(), "count");
        csv(lines, "throughput_wall", t.wallSeconds(), "s");
        csv(lines, "accepted_per_second", t.acceptedPerSecond(), "1/s");
        csv(lines, "accepted_per_second_first_10pct", t.firstTenthPerSecond(), "1/s");
        csv(lines, "accepted_per_second_last_10pct", t.lastTenthPerSecond(), "1/s");
        for (int d = 0; d < t.deciles().length; d++) {
            csv(lines, "accepted_per_second_tenth_" + (d + 1), t.deciles()[d], "1/s");
        }
        csv(lines, "request_latency_p50", t.p50Ms(), "ms");
        csv(lines, "request_latency_p95", t.p95Ms(), "ms");
        csv(lines, "request_latency_max", t.maxMs(), "ms");
        csv(lines, "request_latency_p50_first_10pct", t.firstTenthP50Ms(), "ms");
        csv(lines, "request_latency_p50_last_10pct", t.lastTenthP50Ms(), "ms");
        csv(lines, "plan_event_samples", l.timed(), "count");
        csv(lines, "plan_event_missed", l.missed(), "count");
        csv(lines, "plan_event_latency_median", l.medianMs(), "ms");
        csv(lines, "plan_event_latency_p95", l.p95Ms(), "ms");
        csv(lines, "plan_event_latency_min", l.minMs(), "ms");
        csv(lines, "plan_event_latency_max", l.maxMs(), "ms");
        csv(lines, "post_response_median", l.postMedianMs(), "ms");
        csv(lines, "total_wall", r.wallSeconds(), "s");
        Files.createDirectories(out);
        Path f = out.resolve("api.csv");
        Files.write(f, lines, StandardCharsets.UTF_8);
        return f;
    }

    private static void csv(List<String> lines, String metric, double v, String unit) {
        lines.add(metric + "," + (v == Math.rint(v) && Math.abs(v) < 1e15 ? String.valueOf((long) v)
                : String.format(Locale.ROOT, "%.3f", v)) + "," + unit);
    }
}
