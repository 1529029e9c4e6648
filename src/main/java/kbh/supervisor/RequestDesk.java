package kbh.supervisor;

import java.util.List;
import kbh.planner.PlannerTimeoutException;
import kbh.planner.PolicyException;
import kbh.service.ExecutivePlan;

/**
 * Requests taken in and withdrawn, on the planner thread: a form is completed
 * and checked by the setting's Policy-Base, its service made from the
 * Task-Procedure Base, and planned before it is accepted, or it is refused
 * with the Policy-Base's reason; a cancel takes a request out wherever it
 * stands, if the cancellation policy lets the user. Part of {@link Planning},
 * whose state it works on.
 */
final class RequestDesk {
    private final Planning p;

    RequestDesk(Planning planning) {
        this.p = planning;
    }

    /**
     * The door's intake, the same for every front-end: the form's fields, the service its word names, the access
     * policy for the acting user (who requests), then the setting's intake against the Policy-Base, once each.
     *
     * @param fleetOutstanding a fleet's other outstanding requests, which the setting's intake weighs with this
     *     robot's (empty for a lone robot)
     * @return accepted with its id and the plan that holds it, or refused with why (planner thread)
     */
    Ack accept(RequestForm typed, List<Request> fleetOutstanding) {
        Checked c = check(typed, fleetOutstanding);
        if (c.refused() != null) {
            return c.refused();
        }
        long id = c.id();
        if (c.policyRefusal() != null) {
            return refuse(c.request(), id, c.policyRefusal());
        }
        Request r = c.request();
        try {
            p.requests().accept(r);
        } catch (RuntimeException e) {
            p.services().remove(id); // the journal refused it (a full disk): not taken, not planned
            throw e;
        }
        p.memory().recorder().opened(id, r.service(), r.requestedBy(), r.requestedFor(), p.core().simMillis());
        String text = p.setting().words().received(r);
        if (text != null) {
            p.core().timeline().add(p.core().simMillis(), kbh.util.EventKind.REQUEST, text, id);
        }
        p.putInForce(c.plan());
        p.publish();
        if (p.core().serviceStarted() && p.replanning().acceptanceChangesTheDrive()) {
            // What is printed is what is done: either the robot turns now, or it drives the leg under way first.
            String summary = preempts(id) ? p.inForce().summary() : p.summaryFromHere();
            p.core().timeline().add(p.core().simMillis(), kbh.util.EventKind.PLAN, Planning.RESCHEDULED + summary, id);
            p.shown(p.inForce().summary());
        }
        return Ack.accepted(id, "request " + id + " accepted", p.inForce());
    }

    /**
     * The door's checks alone, for a fleet's request that no robot may take now: the answer this door would give,
     * but nothing is accepted, recorded or planned (planner thread).
     *
     * @return accepted (not taken) with the form's id, or the refusal this door would give
     */
    Ack checkOnly(RequestForm typed, List<Request> fleetOutstanding) {
        Checked c = check(typed, fleetOutstanding);
        if (c.refused() != null) {
            return c.refused();
        }
        p.services().remove(c.id());
        return c.policyRefusal() != null ? Ack.refused(c.request() == null ? 0 : c.id(), c.policyRefusal(), p.inForce())
                : Ack.accepted(c.id(), "request " + c.id() + " may be taken", p.inForce());
    }

    /**
     * What the door's checks made of a form: a refusal that records nothing (a form it cannot read, the access
     * policy, the quota), or the request, with the Policy-Base's refusal of it or the trial plan that holds it.
     */
    private record Checked(Ack refused, long id, Request request, String policyRefusal, ExecutivePlan plan) {
        static Checked refused(Ack a) {
            return new Checked(a, 0, null, null, null);
        }
    }

    private Checked check(RequestForm typed, List<Request> fleetOutstanding) {
        String missing = typed.missingField();
        if (missing != null) {
            return Checked.refused(Ack.refused(Ack.Kind.MALFORMED, "the request has no '" + missing + "'", null,
                    p.inForce()));
        }
        String unreadable = FormText.problem(typed); // before any of it reaches Prolog
        if (unreadable != null) {
            return Checked.refused(Ack.refused(Ack.Kind.MALFORMED, unreadable, null, p.inForce()));
        }
        String service = p.setting().serviceNamed(typed.service());
        if (service == null) {
            return Checked.refused(Ack.refused(Ack.Kind.POLICY, "unknown service '"
                    + kbh.util.Printable.inLine(typed.service()) + "': " + serviceGuess(typed.service()) + "provides "
                    + String.join(", ", p.setting().services()), null, p.inForce()));
        }
        // A person may be named by id or by name, in any case, at every front-end.
        String named = p.setting().personId(typed.requestedFor());
        String forId = named != null ? named : typed.requestedFor();
        String person = personGuess(forId);
        if (person != null) {
            // A typo gets the nearest ids; a name nobody is like goes on, and the Policy-Base refuses it with its reason.
            return Checked.refused(Ack.refused(Ack.Kind.POLICY, "nobody is '"
                    + kbh.util.Printable.inLine(typed.requestedFor()) + "'; did you mean " + person + "?", null,
                    p.inForce()));
        }
        RequestForm form = new RequestForm(typed.id(), typed.requestedBy(), service, forId, typed.from(), typed.to(),
                typed.item());
        Door.Refusal denied = p.door().request(form.requestedBy(), service, form.requestedFor());
        if (denied != null) {
            return Checked.refused(Ack.refused(Ack.Kind.ACCESS, denied.sentence(), denied.rule(), p.inForce()));
        }
        // A form with an id is handed in again after a restart (or is an office case's numbered object, entered by
        // the operator): it was taken once already, so it does not count against the quota a second time.
        if (form.id() == 0) {
            long mine = p.requests().outstanding().stream().filter(r -> r.requestedBy().equals(form.requestedBy()))
                    .count();
            Door.Refusal full = p.door().quota(form.requestedBy(), mine);
            if (full != null) {
                return Checked.refused(Ack.refused(Ack.Kind.QUOTA, full.sentence(), full.rule(), p.inForce()));
            }
        }
        long id = form.id() > 0 ? form.id() : p.requests().nextId();
        if (p.requests().get(id) != null) {
            return Checked.refused(Ack.refused(Ack.Kind.MALFORMED, "request id " + id + " is taken by another request",
                    null, p.inForce()));
        }
        try {
            List<Request> outstanding = p.requests().outstanding();
            if (!fleetOutstanding.isEmpty()) {
                outstanding = new java.util.ArrayList<>(outstanding);
                outstanding.addAll(fleetOutstanding);
            }
            Setting.Intake in = p.setting().intake(form, id, outstanding);
            if (in.malformed()) {
                return Checked.refused(Ack.refused(Ack.Kind.MALFORMED, in.refusal(), null, p.inForce()));
            }
            if (in.refusal() != null) {
                return new Checked(null, id, in.request(), in.refusal(), null);
            }
            Request r = in.request();
            p.services().put(id, p.setting().service(r));
            // Planned before it is accepted: a request the planner cannot plan is refused, the plan in force stays.
            List<Request> trial = p.waiting();
            trial.add(r);
            return new Checked(null, id, r, null, p.plan(trial));
        } catch (PlannerTimeoutException | PolicyException e) {
            // The new request is not accepted; the plan in force stays.
            p.services().remove(id);
            Request r = new Request(id, form.service(), form.requestedBy(), form.requestedFor(), form.from(), form.to(),
                    form.item());
            return new Checked(null, id, r, e.getMessage(), null);
        }
    }

    /**
     * @return whether the request just accepted turns the robot mid-leg; a policy that fails to answer turns it not
     *     (the request stays accepted, and the timeline says why)
     */
    private boolean preempts(long id) {
        try {
            return p.preemptLegFor(id);
        } catch (PlannerTimeoutException | PolicyException e) {
            p.core().timeline().add(p.core().simMillis(), kbh.util.EventKind.PLANNER_ERROR, "The leg policy did not answer"
                    + " whether request " + id + " may stop the leg under way (" + e.getMessage() + "); the leg is"
                    + " driven to its end", id);
            return false;
        }
    }

    /** @return "did you mean medicine (deliverMedicine)? The robot " for a mistyped service word, else "the robot " */
    private String serviceGuess(String typed) {
        java.util.Map<String, String> words = new java.util.LinkedHashMap<>();
        for (String s : p.setting().services()) {
            words.put(s, s);
            String w = p.setting().consoleWord(s);
            if (w != null) {
                words.put(w, s);
            }
        }
        String guess = kbh.util.Typos.closest(typed, words.keySet());
        if (guess == null) {
            return "the robot ";
        }
        String service = words.get(guess);
        return "did you mean " + guess + (guess.equals(service) ? "" : " (" + service + ")") + "? The robot ";
    }

    /**
     * @return "p03 (patient C. Lee, VIP Patient)" for an id one edit from one person's (ids are short), "p01, p02
     *     or p03" when it is one edit from several, or null when it is a known id or like none
     */
    private String personGuess(String typed) {
        java.util.Map<String, String> people = p.setting().people();
        if (typed == null || people.containsKey(typed)) {
            return null;
        }
        List<String> near = kbh.util.Typos.nearest(typed, people.keySet(), 1);
        if (near.isEmpty()) {
            return null;
        }
        if (near.size() == 1) {
            return near.get(0) + " (" + people.get(near.get(0)) + ")";
        }
        List<String> shown = near.subList(0, Math.min(near.size(), 4));
        return String.join(", ", shown.subList(0, shown.size() - 1)) + " or " + shown.get(shown.size() - 1)
                + (near.size() > shown.size() ? " (or " + (near.size() - shown.size()) + " more ids as near)" : "");
    }

    /** A request with a record is refused on the timeline; one the p.setting() could not even read gets no id. */
    private Ack refuse(Request r, long id, String why) {
        if (r == null) {
            return Ack.refused(0, why, p.inForce());
        }
        p.requests().refuse(r, why);
        p.core().timeline().add(p.core().simMillis(), kbh.util.EventKind.REFUSED, "Request " + id + " refused: " + why, id);
        return Ack.refused(id, why, p.inForce());
    }

    /** @return what the cancel did (planner thread) */
    CancelResult cancel(long id, String by, boolean checkPolicy) {
        Request r = p.requests().get(id);
        if (r == null) {
            return CancelResult.UNKNOWN;
        }
        if (!p.requests().isOutstanding(id)) {
            return CancelResult.NOT_OUTSTANDING;
        }
        if (checkPolicy && !p.setting().mayCancel(by, r, p.requests().outstanding())) {
            return CancelResult.NOT_ALLOWED;
        }
        p.requests().cancel(id, by);
        p.memory().recorder().cancelled(id, by, p.core().simMillis());
        boolean aboard = p.round().withdraw(id);
        // The cancellation procedure is queued before the leg under way is stopped, so the robot drives it next; an
        // object on board that the policy has ride back with the round is counted for the report at the start.
        boolean ridesBack = p.breakOff(id) && aboard;
        if (ridesBack) {
            p.round().bringBack();
        }
        // What is printed is what is done: the object does not vanish from the robot's tray.
        p.core().timeline().add(p.core().simMillis(), kbh.util.EventKind.CANCELLED, "Request " + id + " cancelled by " + by
                + (ridesBack ? "; its object stays on board and goes back to " + p.setting().startPoint().name()
                + " with the robot (the cancellation procedure)" : ""), id);
        p.replanNow("cancel");
        p.abortLegIfNobodyLeft(); // the leg under way stops when nobody is served any more where the robot is going
        return CancelResult.CANCELLED;
    }
}
