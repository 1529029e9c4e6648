package kbh.planner;

import java.util.ArrayList;
import java.util.List;
import org.jpl7.Atom;
import org.jpl7.Compound;
import org.jpl7.Term;

/**
 * What the Java side asks of a Policy-Base: the predicates the KB Planner,
 * the Service Coordinator and the console call. A knowledge-base
 * administrator may change every rule, but a folder that lacks one of these
 * is a wiring error: it fails at start-up, naming what is missing, not in the
 * middle of a service.
 */
public final class PolicyContract {
    /** The office Policy-Base (section 5.2 and the execution-time policies). */
    public static final List<String> OFFICE = List.of("object_facts:object/5", "person_facts:person/6",
            "room_facts:room/1", "policy_confid_delivery:confid_delivery/1", "policy_confid_delivery:confid_rcvr_set/1",
            "plan_obj_delivery:delivery_list/1", "plan_obj_delivery:delivery_location/1",
            "plan_obj_delivery:unranked_receiver/2", "delivery_execution_policy:delivery_visits/1",
            "delivery_execution_policy:objects_for/2", "delivery_execution_policy:can_receive/1",
            "delivery_execution_policy:object_kind/2", "delivery_execution_policy:failure_action/3",
            "delivery_execution_policy:service_start_point/1", "delivery_execution_policy:requester/1",
            "delivery_execution_policy:may_request/1", "delivery_execution_policy:may_cancel/2",
            "delivery_execution_policy:visit_notes/1", "delivery_execution_policy:plan_refusal/1",
            "delivery_execution_policy:refusal_text/2",
            "explain_plan:explain_plan/1", "task_procedure_base:service/1", "task_procedure_base:service_chain/2",
            "task_procedure_base:service_words/2", "task_procedure_base:console_word/2",
            "task_procedure_base:replanning/1", "task_procedure_base:object_tasks/2");

    /** The hospital Policy-Base (section 5.3). */
    public static final List<String> HOSPITAL = List.of("service_request_facts:service_request/6",
            "user_facts:user/5", "location_facts:location/1", "sorted_service_request:sorted_service_request/1",
            "sorted_service_request:invalid_request/2", "sorted_service_request:reason_text/2",
            "service_plan:service_plan/1", "location_name2id:location_id/2",
            "service_execution_policy:robot_start_location/1", "service_execution_policy:may_cancel/2",
            "explain_plan:explain_plan/1", "task_procedure_base:service/1", "task_procedure_base:service_chain/2",
            "task_procedure_base:service_words/2", "task_procedure_base:console_word/2",
            "task_procedure_base:service_tasks/6", "task_procedure_base:replanning/1");

    /**
     * The one setting contract every folder exports (module setting_contract, src/main/prolog/README.md, "The
     * setting contract"): the questions the Executive Supervisor's one setting class asks, whatever the setting.
     */
    public static final List<String> SETTING = List.of("setting_contract:start_point/2",
            "setting_contract:form/1", "setting_contract:timeline/1", "setting_contract:retry_limit/1",
            "setting_contract:people/1", "setting_contract:requesters/1", "setting_contract:intake/3",
            "setting_contract:request_tasks/2", "setting_contract:request_label/2", "setting_contract:plan/3",
            "setting_contract:explanation/2", "setting_contract:may_cancel/3", "setting_contract:arrival/9",
            "setting_contract:handover_wait/3", "setting_contract:cancellation/3",
            "setting_contract:preempts_leg/3", "setting_contract:clear_requests/0");

    private PolicyContract() {
    }

    /** @return "a, b" or "14 predicates (a, b, c, ...)" */
    public static String describe(List<String> missing) {
        if (missing.size() <= 3) {
            return String.join(", ", missing);
        }
        return missing.size() + " predicates (" + String.join(", ", missing.subList(0, 3)) + ", ...)";
    }

    /**
     * @return the predicates of the contract a Policy-Base folder is meant for: the one its kbh_setting.P names;
     *     for a folder without one (written before settings were folders), judged by its files; or an empty list
     */
    public static List<String> forFolder(java.nio.file.Path dir) {
        if (PolicyFiles.has(dir, SettingFolder.FILE)) {
            return SettingFolder.read(dir).contract() == SettingFolder.Contract.OBJECTS ? OFFICE : HOSPITAL;
        }
        return byFiles(dir);
    }

    /** @return the contract of a folder without kbh_setting.P, judged by the modules it has */
    static List<String> byFiles(java.nio.file.Path dir) {
        if (PolicyFiles.has(dir, "plan_obj_delivery.P")) {
            return OFFICE;
        }
        if (PolicyFiles.has(dir, "sorted_service_request.P")) {
            return HOSPITAL;
        }
        return List.of();
    }

    /**
     * @param kb a loaded Policy-Base
     * @param required predicate indicators "module:name/arity"
     * @throws PolicyLoadException naming every missing predicate
     */
    public static void check(KBPlanner kb, List<String> required) {
        List<String> missing = new ArrayList<>();
        for (String pi : required) {
            String module = pi.substring(0, pi.indexOf(':'));
            String name = pi.substring(pi.indexOf(':') + 1, pi.lastIndexOf('/'));
            int arity = Integer.parseInt(pi.substring(pi.lastIndexOf('/') + 1));
            Term indicator = new Compound(":", new Term[] {new Atom(module),
                new Compound("/", new Term[] {new Atom(name), new org.jpl7.Integer(arity)})});
            if (!kb.holds("current_predicate(?)", indicator)) {
                missing.add(pi);
            }
        }
        if (!missing.isEmpty()) {
            throw new PolicyLoadException("the Policy-Base in " + kb.policyDir() + " lacks " + describe(missing)
                    + ", which KBH calls (is --kb the right folder for this scenario?)", List.of());
        }
    }
}
