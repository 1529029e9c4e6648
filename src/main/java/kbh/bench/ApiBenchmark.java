package kbh.bench;

import java.io.IOException;
import java.io.PrintWriter;
import java.net.http.HttpResponse;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeoutException;
import java.util.stream.Stream;
import kbh.bench.ApiBurst.Call;

/**
 * {@code kbh bench api}: the HTTP API of {@code kbh serve} from outside, as HRI panels see it. The real server is
 * started as a child process ({@code java -jar kbh.jar serve --port 0 --data FRESH --speed 1}, see
 * {@link ServeProcess}) and driven with the JDK's HttpClient ({@link ApiCalls}):
 * <ol>
 * <li>throughput: N clients (logged in separately; the hospital Policy-Base knows two staff, n01 and d01, so each is
 * logged in several times) post hospital requests back to back ({@link ApiBurst}); accepted per second, per-request
 * latency, and how both change as the plan grows (every accepted request is planned together with all outstanding
 * ones, on the one planner thread);</li>
 * <li>latency: in a second fresh server with the service started, one request at a time, from before its POST to
 * its "plan" event ("Service rescheduled: ...") on the event stream ({@link ApiPlanEvents});</li>
 * <li>queue: in a third, one client fills the queue one request at a time, each POST timed to its 201 by how many
 * were outstanding, and the request list is read with the queue full ({@link ApiQueue}).</li>
 * </ol>
 * Every wait is bounded; the child servers are stopped at the end, also on failure. {@link ApiReport} prints the
 * result.
 */
public final class ApiBenchmark {
    /** Bound of the wait for one plan event. */
    static final long EVENT_SECONDS = 15;

    private static final String[] STAFF = {"n01", "d01"};

    /**
     * What to measure.
     *
     * @param clients concurrent clients of the throughput run
     * @param requestsPerClient requests each client posts in the measured part
     * @param warmup requests posted (by all clients together) before it
     * @param latencySamples requests timed from POST to their plan event
     * @param latencyWarmup requests posted on the event stream first, not timed
     * @param phaseSeconds the throughput run's measured part stops posting after this long
     * @param queueSize how full the queue run fills the queue (its POSTs are timed at 10, 100 and this many)
     */
    public record Settings(int clients, int requestsPerClient, int warmup, int latencySamples, int latencyWarmup,
            double phaseSeconds, int queueSize) {
        /** @return the queue sizes the queue run times, ascending */
        int[] queueSizes() {
            return java.util.stream.IntStream.of(10, 100, queueSize).filter(n -> n <= queueSize).distinct().toArray();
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

    /** The three runs. */
    public record Result(Throughput throughput, Latency latency, ApiQueue.Result queue, double wallSeconds) {
        /** @return what went wrong (non-201s, missed events), or an empty list; a time limit reached is a note */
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

    /**
     * @return what the reader should know of a run that is still a result: the throughput run reached
     *     --max-seconds before its clients posted all they were to post (a limit reached is a figure, not a failure)
     */
    public static List<String> notes(Result r) {
        return r.throughput().stoppedAtTimeLimit() ? List.of("the throughput run stopped posting at its time limit"
                + " (--max-seconds): the figures are of what it posted until then") : List.of();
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
    private final ApiCalls api = new ApiCalls();
    /** Every server started, for the shutdown hook as well as for run()'s own cleanup. */
    private final List<ServeProcess> servers = new CopyOnWriteArrayList<>();

    /**
     * @param progress where the run says what it does (one line a step)
     * @throws Failure when this code does not run from a jar (the server is started from it)
     */
    public ApiBenchmark(Settings settings, PrintWriter progress) {
        this.settings = settings;
        this.progress = progress;
        this.jar = ServeProcess.runningJar();
    }

    /** Runs both measurements; the child servers are stopped before it returns or throws. */
    public Result run() throws IOException, InterruptedException {
        long t0 = System.nanoTime();
        // Ctrl-C during a run must not leave servers behind: they are not daemons of this JVM.
        Thread hook = new Thread(this::stopAll, "kbh-bench-api-stop");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            Throughput t;
            try (ServeProcess s = start("throughput")) {
                t = throughput(s);
            }
            Latency l;
            try (ServeProcess s = start("latency")) {
                l = latency(s);
            }
            ApiQueue.Result q;
            try (ServeProcess s = start("queue")) {
                q = queue(s);
            }
            Result r = new Result(t, l, q, (System.nanoTime() - t0) / 1e9);
            stopAll();
            // only after a run that went well: a failed one keeps the data folders and stderr files to look at
            servers.forEach(ServeProcess::delete);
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

    private ServeProcess start(String label) throws IOException, InterruptedException {
        ServeProcess s = ServeProcess.launch(jar, label, progress);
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
        for (ServeProcess s : servers) {
            s.close();
        }
    }

    // ---- the throughput run

    private Throughput throughput(ServeProcess s) throws IOException, InterruptedException {
        String manager = api.login(s, "manager", s.managerSecret());
        Map<String, String> secrets = new LinkedHashMap<>();
        for (String u : STAFF) {
            secrets.put(u, api.addStaff(s, manager, u));
        }
        String[] tokens = new String[settings.clients()];
        for (int i = 0; i < tokens.length; i++) {
            String u = STAFF[i % STAFF.length];
            tokens[i] = api.login(s, u, secrets.get(u));
        }
        int perClientWarm = (settings.warmup() + tokens.length - 1) / tokens.length;
        progress.printf(Locale.ROOT, "bench api: %d clients logged in (%s, each several times); warm-up of %d x %d"
                + " requests%n", tokens.length, String.join(", ", STAFF), tokens.length, perClientWarm);
        progress.flush();
        List<Call> warm = perClientWarm == 0 ? List.of()
                : ApiBurst.post(api, s, tokens, perClientWarm, settings.phaseSeconds(), 0);
        int planBefore = (int) warm.stream().filter(c -> c.status() == 201).count();
        if (planBefore < warm.size()) {
            throw s.failure("the warm-up got answers other than 201: " + ApiBurst.statuses(warm) + "; first: "
                    + ApiBurst.firstErrors(warm));
        }
        progress.printf(Locale.ROOT, "bench api: %d clients x %d requests%n", tokens.length,
                settings.requestsPerClient());
        progress.flush();
        long start = System.nanoTime();
        List<Call> calls = ApiBurst.post(api, s, tokens, settings.requestsPerClient(), settings.phaseSeconds(),
                1_000_000);
        long end = calls.stream().mapToLong(Call::endNs).max().orElse(start);
        Throughput t = ApiBurst.summarize(tokens.length, warm.size(), planBefore, calls, start, end,
                calls.size() < tokens.length * settings.requestsPerClient());
        // Nothing lost: every 201 gave its own id, and the plan in force holds every outstanding request.
        long ids = Stream.concat(warm.stream(), calls.stream()).filter(c -> c.status() == 201).mapToLong(Call::id)
                .distinct().count();
        HttpResponse<String> plan = api.get(s, "/api/plan", tokens[0]);
        int planned = plan.statusCode() == 200 ? api.parse(plan.body()).path("order").size() : -1;
        return new Throughput(t.clients(), t.warmupPosted(), t.planBefore(), t.attempted(), t.accepted(),
                t.statuses(), t.errors(), t.wallSeconds(), t.acceptedPerSecond(), t.firstTenthPerSecond(),
                t.lastTenthPerSecond(), t.deciles(), t.p50Ms(), t.p95Ms(), t.maxMs(), t.firstTenthP50Ms(),
                t.lastTenthP50Ms(), t.stoppedAtTimeLimit(), (int) ids, planned);
    }

    // ---- the queue run

    private ApiQueue.Result queue(ServeProcess s) throws IOException, InterruptedException {
        String manager = api.login(s, "manager", s.managerSecret());
        String token = api.login(s, STAFF[0], api.addStaff(s, manager, STAFF[0]));
        progress.printf(Locale.ROOT, "bench api: one client fills the queue to %d requests, one at a time%n",
                settings.queueSize());
        progress.flush();
        return ApiQueue.run(api, s, token, settings.queueSizes());
    }

    // ---- the latency run

    private Latency latency(ServeProcess s) throws IOException, InterruptedException {
        String manager = api.login(s, "manager", s.managerSecret());
        String token = api.login(s, STAFF[0], api.addStaff(s, manager, STAFF[0]));
        HttpResponse<String> started = api.post(s, "/api/robot/start", token, null);
        s.expect(started, 200, "POST /api/robot/start");
        if (!api.parse(started.body()).path("done").asBoolean()) {
            throw s.failure("POST /api/robot/start did not start the service: " + started.body());
        }
        try (ApiPlanEvents events = api.planEvents(s, token)) {
            events.awaitConnected(s);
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
                long t0 = System.nanoTime();
                HttpResponse<String> r = api.request(s, token, i);
                long t1 = System.nanoTime();
                if (r.statusCode() != 201) {
                    refused++;
                    if (errors.size() < 5) {
                        errors.add(r.statusCode() + " " + r.body());
                    }
                    continue;
                }
                long id = api.parse(r.body()).path("id").asLong();
                try {
                    long at = events.awaitPlan(id, EVENT_SECONDS);
                    if (timed) {
                        ms.add((at - t0) / 1e6);
                        postMs.add((t1 - t0) / 1e6);
                    }
                } catch (TimeoutException e) {
                    missed++;
                    if (errors.size() < 5) {
                        errors.add("no plan event for request " + id + " within " + EVENT_SECONDS + " s");
                    }
                    if (!events.reading()) {
                        throw s.failure("the event stream ended after " + (i + 1) + " requests");
                    }
                } catch (ExecutionException e) {
                    throw s.failure("reading the event stream failed: " + e.getCause());
                }
            }
            Sampler.Timing t = timing(ms);
            Sampler.Timing p = timing(postMs);
            return new Latency(settings.latencySamples(), ms.size(), missed, refused, t.medianMs(), t.p95Ms(),
                    ms.stream().mapToDouble(Double::doubleValue).min().orElse(Double.NaN),
                    ms.stream().mapToDouble(Double::doubleValue).max().orElse(Double.NaN), p.medianMs(), errors);
        }
    }

    /** @return median and p95 of the durations; NaN for none, where Sampler.summarize would fail */
    static Sampler.Timing timing(List<Double> ms) {
        return ms.isEmpty() ? new Sampler.Timing(0, Double.NaN, Double.NaN) : Sampler.summarize(ms);
    }
}
