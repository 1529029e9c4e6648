package kbh.planner;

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
    private final KBPlanner kb;

    /** @param kb a loaded Policy-Base folder that has a task_procedure_base module */
    public TaskProcedureBase(KBPlanner kb) {
        this.kb = kb;
    }

    /** @return the services the robot provides, in the catalogue's order */
    public List<String> services() {
        return Terms.strings(kb.once("findall(S, task_procedure_base:service(S), L)").get("L"));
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

    /** @return how the robot re-plans: "task_boundary" (hospital) or "round" (office) */
    public String replanning() {
        return Terms.text(kb.once("task_procedure_base:replanning(M)").get("M"));
    }
}
