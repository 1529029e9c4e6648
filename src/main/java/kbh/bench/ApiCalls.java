package kbh.bench;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.HttpTimeoutException;
import java.time.Duration;
import java.util.Map;
import java.util.UUID;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.stream.Stream;

/**
 * The calls of {@code kbh serve}'s HTTP API the benchmark makes, as an HRI panel makes them: JSON over HTTP/1.1
 * with a bearer token. One client for both servers; every call is bounded by {@link #CALL_TIMEOUT}.
 */
final class ApiCalls {
    /** Bound of one HTTP call. */
    static final Duration CALL_TIMEOUT = Duration.ofSeconds(30);
    /** Bound of the wait for the event stream's headers, and for its first line after them. */
    static final long EVENTS_CONNECT_SECONDS = 10;

    /** The hospital's patients and their wards (src/main/prolog/hospital/user_facts.P). */
    private static final String[][] PATIENTS = {{"p01", "intensiveCareUnit"}, {"p02", "femaleWard"},
        {"p03", "vipCabin"}, {"p04", "maleWard"}, {"p05", "femaleWard"}};

    private final ObjectMapper json = new ObjectMapper();
    private final HttpClient http = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1)
            .connectTimeout(Duration.ofSeconds(10)).build();

    /** @return the session token of the user */
    String login(ServeProcess s, String user, String secret) throws IOException, InterruptedException {
        HttpResponse<String> r = post(s, "/api/login", null, Map.of("user", user, "secret", secret));
        s.expect(r, 200, "POST /api/login " + user);
        return parse(r.body()).path("token").asText();
    }

    /**
     * Gives a staff member of the Policy-Base an account with a fresh secret.
     *
     * @param managerToken the token of the manager, who alone may add accounts
     * @return the secret, to log in with
     */
    String addStaff(ServeProcess s, String managerToken, String user) throws IOException, InterruptedException {
        String secret = "bench-" + UUID.randomUUID();
        HttpResponse<String> r = post(s, "/api/users", managerToken, Map.of("user", user, "secret", secret));
        s.expect(r, 201, "POST /api/users " + user);
        return secret;
    }

    HttpResponse<String> get(ServeProcess s, String path, String token) throws IOException, InterruptedException {
        return http.send(HttpRequest.newBuilder(s.uri(path)).timeout(CALL_TIMEOUT)
                .header("Authorization", "Bearer " + token).GET().build(), HttpResponse.BodyHandlers.ofString());
    }

    /**
     * @param token null to post without one (login)
     * @param body serialized as JSON; null for an empty body
     */
    HttpResponse<String> post(ServeProcess s, String path, String token, Object body)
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
            // the JDK's message does not say which call timed out
            throw new HttpTimeoutException("POST " + path + " got no answer within " + CALL_TIMEOUT.toSeconds()
                    + " s");
        }
    }

    /**
     * Posts a hospital request, a different one for each n below {@link #DISTINCT} (the Policy-Base refuses a
     * request that repeats an outstanding one of the same user): n picks, as digits of a mixed radix, the
     * patient, the place from, the place to and the service, so that successive requests spread over the wards.
     */
    HttpResponse<String> request(ServeProcess s, String token, int n) throws IOException, InterruptedException {
        String patient = PATIENTS[n % PATIENTS.length][0];
        int from = (n / PATIENTS.length) % PLACES.length;
        String to = PLACES[(from + 1 + (n / (PATIENTS.length * PLACES.length)) % (PLACES.length - 1)) % PLACES.length];
        String service = SERVICES[(n / (PATIENTS.length * PLACES.length * (PLACES.length - 1))) % SERVICES.length];
        return post(s, "/api/requests", token, Map.of("service", service, "for", patient, "from", PLACES[from],
                "to", to));
    }

    /** The rooms of the bundled hospital. */
    private static final String[] PLACES = {"nursesRoom", "doctorsRoom", "supportRoom", "drugStore", "receptionRoom",
        "intensiveCareUnit", "dinningRoom", "diagnosticLab", "femaleWard", "maleWard", "vipCabin"};
    /** The services a nurse or a doctor may ask for any patient. */
    private static final String[] SERVICES = {"deliverMedicine", "guidePatient", "provideInfo", "deliverObject"};
    /** How many different requests {@link #request} makes for one user: 2,200. */
    static final int DISTINCT = PATIENTS.length * PLACES.length * (PLACES.length - 1) * SERVICES.length;

    JsonNode parse(String body) throws JsonProcessingException {
        return json.readTree(body);
    }

    /**
     * Opens GET /api/events and starts reading it; waits up to {@link #EVENTS_CONNECT_SECONDS} for the headers.
     * Close the result to end the stream.
     */
    ApiPlanEvents planEvents(ServeProcess s, String token) throws InterruptedException {
        // No request timeout: it would cut the stream; the wait for the headers is bounded here.
        HttpRequest sse = HttpRequest.newBuilder(s.uri("/api/events?token=" + token))
                .header("Accept", "text/event-stream").GET().build();
        HttpResponse<Stream<String>> stream;
        try {
            stream = http.sendAsync(sse, HttpResponse.BodyHandlers.ofLines())
                    .get(EVENTS_CONNECT_SECONDS, TimeUnit.SECONDS);
        } catch (ExecutionException | TimeoutException e) {
            throw s.failure("GET /api/events did not answer within " + EVENTS_CONNECT_SECONDS + " s: " + e);
        }
        if (stream.statusCode() != 200) {
            stream.body().close();
            throw s.failure("GET /api/events answered " + stream.statusCode());
        }
        return new ApiPlanEvents(stream, json);
    }
}
