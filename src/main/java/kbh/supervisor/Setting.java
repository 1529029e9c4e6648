package kbh.supervisor;

import java.util.List;
import java.util.Map;
import java.util.function.LongFunction;
import kbh.service.ExecutivePlan;
import kbh.service.Service;
import kbh.service.TaskOutcome;
import kbh.service.TaskRef;
import kbh.service.TaskResult;
import kbh.service.Visit;
import kbh.world.Place;

/**
 * A setting of the robot (the hospital, the office, one a knowledge-base
 * administrator writes): what the one Executive Supervisor is given, as a
 * planner server is given its planners. It answers from its Policy-Base and
 * Task-Procedure Base; the supervisor holds the mechanism (threads, states,
 * the request records, the loop). Every method marked "planner thread" is
 * called only there, so the setting's KB Planner is entered from one thread.
 */
public interface Setting {
    /** @return e.g. "hospital": the setting's name, from its folder's kbh_setting.P */
    String name();

    /** @return e.g. "the hospital": how the HRI panels name the place (kbh_setting.P) */
    String title();

    /** @return "requests" or "objects": the planning contract of the setting's folder, which shapes its forms */
    String contract();

    /** @return where the robot starts and returns, resolved in the world */
    Place startPoint();

    /**
     * @return true when the robot plans at its start and goes out on rounds (the office: requests made while it
     *     is out wait for the next round); false when it re-plans at every task boundary (the hospital)
     */
    boolean plansRounds();

    /** @return "nurse A. Mim" for a user id, or the id */
    String describeUser(String userId);

    /** @return the people who may use the HRI Panel: id to a description */
    Map<String, String> people();

    /** @return the id of a person typed by id or by name, any case, or null when nobody is so called */
    String personId(String key);

    /** @return who enters requests for others at a desk (the office's secretary), as read at start-up */
    List<String> requesters();

    /** @return the request form (the setting contract's form/1), as read at start-up: every front-end draws it */
    kbh.planner.FormLayout form();

    /**
     * The Policy-Base's knowledge changed (a person's facts, who is absent): reads the people again, and plans made
     * from answers kept before are made anew (planner thread).
     */
    void knowledgeChanged();

    /** @return the services a request may name, in the Task-Procedure Base's order, as read at start-up */
    List<String> services();

    /**
     * @return the service a word names: the service's own name or its console word (console_word/2), in any case;
     *     null when the Task-Procedure Base has neither
     */
    String serviceNamed(String word);

    /** @return the short word people type for a service (console_word/2), or null when it has none */
    String consoleWord(String service);

    /**
     * @return how many times one task of a round is tried at most, whatever the failure action says (the setting
     *     contract's retry_limit/1: the office's retry_limit/1, else 10, so that a policy cannot loop), read at
     *     start-up
     */
    int retryLimit();

    /** @return the Policy-Base's access policy, or null when the folder has none */
    kbh.planner.AccessPolicy accessPolicy();

    /** @return a service as people say it ("deliver medicine"), as read at start-up */
    String serviceWords(String service);

    // ---- planner thread

    /**
     * Completes a form into a request (the office fills in from and to) and checks it against the Policy-Base
     * with the outstanding requests.
     *
     * @return the request, or a refusal naming what is wrong
     */
    Intake intake(RequestForm form, long id, List<Request> outstanding);

    /**
     * Intake's answer: the request, or the Policy-Base's reason for refusing it.
     *
     * @param malformed true when the form lacks a field of this setting or has one it does not take (nothing was
     *     asked of the Policy-Base)
     */
    record Intake(Request request, String refusal, boolean malformed) {
        public Intake(Request request, String refusal) {
            this(request, refusal, false);
        }

        /** @return a refusal of a form this setting cannot read */
        public static Intake malformed(String why) {
            return new Intake(null, why, true);
        }
    }

    /** @return the executive service of an accepted request, with its tasks from the Task-Procedure Base */
    Service service(Request r);

    /**
     * Plans requests (all outstanding ones, or those waiting for the next round).
     *
     * @param services each request's service, whose done tasks are not visited again
     */
    ExecutivePlan plan(List<Request> requests, LongFunction<Service> services);

    /** @return the Policy-Base's explanation of the plan of these requests, step by step */
    List<kbh.planner.ExplanationStep> explain(List<Request> requests);

    /**
     * The sentences of an explanation that are about one request, for a panel that shows each step of the plan
     * with its why (any thread: it reads the steps and what the setting read at start-up).
     *
     * @param steps what {@link #explain} gave
     * @return the steps that name the request, or the lines that speak of it
     */
    default List<String> whyAbout(Request r, List<kbh.planner.ExplanationStep> steps) {
        return kbh.planner.ExplanationStep.about(r.id(), steps);
    }

    /**
     * @return the outstanding requests this user may withdraw, by the Policy-Base's cancellation policy, asked
     *     in one question that carries the outstanding requests (linear in them, whatever a panel lists)
     */
    java.util.Set<Long> cancellable(String userId, List<Request> outstanding);

    /** @return whether the Policy-Base lets this user withdraw this outstanding request */
    default boolean mayCancel(String userId, Request r, List<Request> outstanding) {
        return cancellable(userId, outstanding).contains(r.id());
    }

    /**
     * Whether a request just accepted may stop the leg the robot drives for another one, so that the robot turns
     * to serve it first (the setting contract's preempts_leg/3: the leg policy, and preempts/2); planner thread.
     *
     * @return false where legs are driven to their end (the thesis's re-planning at task boundaries)
     */
    boolean preemptsLeg(Request next, Request current, List<Request> outstanding);

    /**
     * Decides what became of one task of a visit: the execution-time policies (hand-over, failure actions).
     *
     * @param visit the visit the robot made (its place is where the robot is)
     * @param round the requests of the round under way, for the policies that look at the whole round
     */
    TaskResult arrived(TaskRef task, Visit visit, Service s, Request r, TaskOutcome how, List<Request> round);

    /**
     * How long the robot waits at this task for a confirmation that the hand-over took place (received ID), when
     * it is run with confirmed hand-overs (planner thread).
     *
     * @return simulated seconds, or -1 when the task is no hand-over (or the Policy-Base says nothing)
     */
    double handOverWait(TaskRef task, Service s, Request r);

    /**
     * What the robot does with what it carries for a request that ended before its service was done (cancelled,
     * or failed): the Policy-Base's cancellation procedure for the tasks already done (planner thread).
     *
     * @return the steps, in order; none when it carries nothing for the request
     */
    Cancellation cancellationProcedure(Service s, Request r);

    /**
     * The Policy-Base's cancellation procedure of a request broken off.
     *
     * @param steps where the robot takes the person or the goods before its next visit, in order
     * @param withTheRound true when what is on board rides back to the start with the round instead
     */
    record Cancellation(List<BreakOffStep> steps, boolean withTheRound) {
        /** Nothing to do: nothing was taken on board. */
        public static final Cancellation NONE = new Cancellation(List.of(), false);
    }

    /**
     * One step of a cancellation procedure.
     *
     * @param place where the robot takes the person or the goods (a place of the world, by name or id)
     * @param purpose said when it sets off
     * @param outcome said when it is there: what became of the person or the goods
     */
    record BreakOffStep(String place, String purpose, String outcome) {
    }

    // ---- words

    /** @return how the timeline says what the robot does, in the style the setting's contract names */
    TimelineWords words();
}
