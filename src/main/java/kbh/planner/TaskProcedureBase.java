package kbh.planner;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.jpl7.Term;

/**
 * The Task-Procedure Base of the thesis's 8-component deployment model
 * (section 4.3), beside the Policy-Base in the same folder: the catalogue of
 * services (module {@code task_procedure_base}) — each service's name, its
 * is-a parent, whom it may be for, its words, and its tasks. Java keeps no
 * list of services: a knowledge-base administrator adds one in Prolog.
 */
public final class TaskProcedureBase {
    /** One task of a service's procedure: go to a place and do something there. */
    public record Step(String place, String purpose) {
    }

    private final KBPlanner kb;

    /** @param kb a loaded Policy-Base folder that has a task_procedure_base module */
    public TaskProcedureBase(KBPlanner kb) {
        this.kb = kb;
    }

    /** @return the services the robot provides, in the catalogue's order */
    public List<String> services() {
        return Terms.strings(kb.once("findall(S, task_procedure_base:service(S), L)").get("L"));
    }

    /** @return true when the catalogue has this service */
    public boolean has(String service) {
        return kb.holds("task_procedure_base:service(?)", Terms.atom(service));
    }

    /** @return the service and its is-a ancestors, nearest first (deliverMedicine, deliverObject) */
    public List<String> chain(String service) {
        return Terms.strings(kb.once("task_procedure_base:service_chain(?, C)", Terms.atom(service)).get("C"));
    }

    /** @return the service as people say it, e.g. "deliver medicine" */
    public String words(String service) {
        return Terms.text(kb.once("task_procedure_base:service_words(?, W)", Terms.atom(service)).get("W"));
    }

    /** @return the console's short words for services, e.g. medicine to deliverMedicine, in order */
    public Map<String, String> consoleWords() {
        Map<String, String> out = new LinkedHashMap<>();
        for (Term t : Terms.list(kb.once("findall(W-S, task_procedure_base:console_word(W, S), L)").get("L"))) {
            out.putIfAbsent(Terms.text(t.arg(1)), Terms.text(t.arg(2)));
        }
        return out;
    }

    /**
     * @return the categories of object the desk takes (object_category/1), in the catalogue's order; empty when
     *     the Task-Procedure Base names none (the hospital's, or an office copy from before issue 22)
     */
    public List<String> categories() {
        if (!kb.holds("current_predicate(task_procedure_base:object_category/1)")) {
            return List.of();
        }
        return Terms.strings(kb.once("findall(C, task_procedure_base:object_category(C), L)").get("L"));
    }

    /** @return why the desk does not take an object of this category (category_refusal/2), or null when it does */
    public String categoryRefusal(String category) {
        if (!kb.holds("current_predicate(task_procedure_base:category_refusal/2)")) {
            return null;
        }
        Map<String, Term> r = kb.once("task_procedure_base:category_refusal(?, T)", Terms.atom(category));
        return r == null ? null : Terms.text(r.get("T"));
    }

    /**
     * @param index the task's place in the procedure, from 0
     * @return what the task does (take, hand, meet, ...: service_task_kind/3), or null when the Task-Procedure
     *     Base gives it no kind (or is an older copy without task kinds)
     */
    public String taskKind(String service, int index) {
        if (!kb.holds("current_predicate(task_procedure_base:service_task_kind/3)")) {
            return null;
        }
        Map<String, Term> r = kb.once("task_procedure_base:service_task_kind(?, ?, K)", Terms.atom(service),
                Terms.integer(index + 1L));
        return r == null ? null : Terms.text(r.get("K"));
    }

    /** @return how the robot re-plans: "task_boundary" (hospital) or "round" (office) */
    public String replanning() {
        return Terms.text(kb.once("task_procedure_base:replanning(M)").get("M"));
    }

    /** @return the task procedure of one request of a service, in order */
    public List<Step> tasks(String service, String by, String forWhom, String from, String to) {
        // A service with no procedure along its is-a chain raises existence_error(task_procedure, S): say it plainly.
        Map<String, Term> r = kb.once("catch(task_procedure_base:service_tasks(?, ?, ?, ?, ?, Tasks),"
                + " error(existence_error(task_procedure, _), _), fail)", Terms.atom(service), Terms.atom(by),
                Terms.atom(forWhom), Terms.atom(from), Terms.atom(to));
        if (r == null) {
            throw new PolicyException("the Task-Procedure Base has no task procedure for " + service + " nor for a"
                    + " service it is-a (add a task_procedure/7 clause, or an is_a/2 parent, in task_procedure_base.P)");
        }
        return steps(r.get("Tasks"));
    }

    /** @return task(Place, Purpose) terms of a Prolog list as steps */
    static List<Step> steps(Term list) {
        List<Step> out = new ArrayList<>();
        for (Term t : Terms.list(list)) {
            out.add(new Step(Terms.text(t.arg(1)), Terms.text(t.arg(2))));
        }
        return out;
    }
}
