package kbh.server;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.LongPredicate;
import kbh.server.store.RequestPool;

/**
 * The panels of a fleet whose robots run in processes of their own (kbh serve --store postgresql://... --robot
 * NAME): any process shows every robot and brakes any. Each process writes, with its robot's report, what a panel
 * shows of it; a brake or a release of another process's robot is asked through the database and carried out by
 * that process at its next round (every {@link PoolClaims#EVERY_MS} ms), which writes its answer.
 */
final class PoolPanels {
    /** How long a panel's brake or release waits for the other process's answer: a few of its rounds. */
    static final long ANSWER_WAIT_MS = 3_000;

    private final RequestPool pool;
    private final PoolClaims claims;

    PoolPanels(RequestPool pool, PoolClaims claims) {
        this.pool = pool;
        this.claims = claims;
    }

    /**
     * @return the robot as every process's panels read it: its view (all it does), its pose event's part, its plan
     *     and the explanation of its plan (the reader hides what its caller may not see)
     */
    static String written(Views.RobotView view, Map<String, Object> pose, Views.RobotPlanView plan,
            List<kbh.planner.ExplanationStep> why) {
        try {
            return ApiJson.MAPPER.writeValueAsString(Map.of("view", view, "pose", pose, "plan", plan, "why", why));
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("a robot's view could not be written as JSON", e);
        }
    }

    /** Another process's robot's plan and its explanation, as last written. */
    record Explained(Views.RobotPlanView plan, List<kbh.planner.ExplanationStep> why) {
    }

    /** @return the other robots' plans with their explanations, as last written, in name order */
    List<Explained> plans() {
        List<Explained> out = new ArrayList<>();
        for (JsonNode n : written()) {
            out.add(new Explained(ApiJson.MAPPER.convertValue(n.get("plan"), Views.RobotPlanView.class),
                    ApiJson.MAPPER.convertValue(n.get("why"), new com.fasterxml.jackson.core.type.TypeReference<
                            List<kbh.planner.ExplanationStep>>() { })));
        }
        return out;
    }

    /** @return the names of the other robots that reported within the lease, in name order */
    List<String> others() {
        return claims.others().stream().map(RequestPool.Reported::name).toList();
    }

    /**
     * @param visible whether the caller may see the request of this id (the robot's view then says which it serves)
     * @return the other robots as their processes last wrote them
     */
    List<Views.RobotView> views(LongPredicate visible) {
        List<Views.RobotView> out = new ArrayList<>();
        for (JsonNode n : written()) {
            Views.RobotView v = ApiJson.MAPPER.convertValue(n.get("view"), Views.RobotView.class);
            boolean shown = v.serving() == null || visible.test(v.serving());
            out.add(shown ? v : new Views.RobotView(v.state(), v.serviceStarted(), v.x(), v.y(), v.yawDeg(), v.t(),
                    v.clock(), "serving another person's request", v.target(), null, v.name()));
        }
        return out;
    }

    /** @return the other robots' parts of a pose event (a fleet's map draws each), as last written */
    List<Map<String, Object>> poses() {
        List<Map<String, Object>> out = new ArrayList<>();
        for (JsonNode n : written()) {
            out.add(ApiJson.MAPPER.convertValue(n.get("pose"), new com.fasterxml.jackson.core.type.TypeReference<
                    Map<String, Object>>() { }));
        }
        return out;
    }

    private List<JsonNode> written() {
        List<JsonNode> out = new ArrayList<>();
        for (RequestPool.Reported r : claims.others()) {
            if (r.view() != null) {
                try {
                    out.add(ApiJson.MAPPER.readTree(r.view()));
                } catch (JsonProcessingException e) {
                    // Written by another process's KBH: a row that does not read is left out, not shown half.
                }
            }
        }
        return out;
    }

    /**
     * Asks another process's robot to carry out a command, as the user, and waits for its answer. A brake not
     * answered in time stays asked (the robot brakes at its next round); any other command is withdrawn then, unless
     * the robot's process took it meanwhile (its answer is then awaited as long again).
     *
     * @return the answer ("r2: braked"), or null when none came in time
     */
    String ask(String robot, String command, String user) throws InterruptedException {
        return answers(List.of(pool.ask(robot, command, user)), !command.equals("brake")).get(0);
    }

    /** Asks every other robot at once, then waits for their answers together. @return by robot, null where none */
    Map<String, String> askAll(String command, String user) throws InterruptedException {
        List<String> robots = others();
        List<Long> asked = new ArrayList<>();
        for (String r : robots) {
            asked.add(pool.ask(r, command, user));
        }
        List<String> answers = answers(asked, !command.equals("brake"));
        Map<String, String> out = new java.util.LinkedHashMap<>();
        for (int i = 0; i < robots.size(); i++) {
            out.put(robots.get(i), answers.get(i));
        }
        return out;
    }

    private List<String> answers(List<Long> asked, boolean withdrawUnanswered) throws InterruptedException {
        String[] answers = new String[asked.size()];
        boolean[] given = new boolean[asked.size()]; // answered, or withdrawn: nothing more to wait for
        int open = await(asked, answers, given, ANSWER_WAIT_MS);
        if (open > 0 && withdrawUnanswered) {
            for (int i = 0; i < given.length; i++) {
                if (!given[i] && pool.withdraw(asked.get(i))) {
                    given[i] = true;
                    open--;
                }
            }
            if (open > 0) {
                await(asked, answers, given, ANSWER_WAIT_MS); // taken before it was withdrawn: its answer comes
            }
        }
        return java.util.Arrays.asList(answers);
    }

    /** Polls the answers until all came or the time is up. @return how many did not come */
    private int await(List<Long> asked, String[] answers, boolean[] given, long ms) throws InterruptedException {
        long deadline = System.nanoTime() + ms * 1_000_000;
        int open = 0;
        for (boolean g : given) {
            open += g ? 0 : 1;
        }
        while (open > 0) {
            for (int i = 0; i < answers.length; i++) {
                if (!given[i] && (answers[i] = pool.answerOf(asked.get(i))) != null) {
                    given[i] = true;
                    open--;
                }
            }
            if (open == 0 || System.nanoTime() > deadline) {
                break;
            }
            Thread.sleep(50);
        }
        return open;
    }
}
