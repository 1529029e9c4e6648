package kbh.setting;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.planner.KBPlanner;
import kbh.planner.PolicyException;
import kbh.service.DeliverObject;
import kbh.service.Service;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
import kbh.testing.PolicyBaseCopy;
import kbh.util.KbhHome;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Services a knowledge-base administrator writes into the Task-Procedure Base:
 * the setting makes them from Prolog alone, and a broken one is named, not run.
 */
class PolicySettingTest {
    @Test
    void servicesComeFromTheTaskProcedureBaseAndABrokenOneIsNamed(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        Path tpb = kb.resolve("task_procedure_base.P");
        Files.writeString(tpb, Files.readString(tpb) + "\nservice(fetchBlood).\nis_a(fetchBlood, deliverObject).\n"
                + "object_carried(fetchBlood, 'blood sample').\nservice(sing).\nrequested_for(sing, patient).\n"
                + "service(tour).\nrequested_for(tour, patient).\ntask_procedure(tour, _, _, For, From, To,"
                + " [task(From, \"meet\"), task(reception, \"wave\"), task(To, \"leave\")]) :- atom(For).\n");
        PolicySetting setting = new PolicySetting(new KBPlanner(kb,
                KBPlanner.DEFAULT_TIME_LIMIT), WorldModel.load(KbhHome.worlds().resolve("hospital.world")));
        assertEquals(List.of("guidePatient", "deliverMedicine", "provideInfo", "deliverObject", "fetchBlood", "sing",
                "tour"), setting.services(), "the catalogue's order, read from Prolog");

        Service blood = setting.service(new Request(1, "fetchBlood", "n01", "p02", "femaleWard", "diagnosticLab", null));
        assertTrue(blood instanceof DeliverObject, "is-a deliverObject runs as a DeliverObject");
        assertEquals("take the blood sample from n01", blood.tasks().get(0).purpose());
        assertEquals("diagnosticLab", blood.tasks().get(1).place());

        // The Policy-Base refuses both at intake (invalid_request/2), so plan, scenario and console agree.
        PolicySetting.Intake sing = setting.intake(new RequestForm("n01", "sing", "p02", "femaleWard", "maleWard"), 5,
                List.of());
        assertEquals("the Task-Procedure Base has no task procedure for sing nor for a service it is-a (add a"
                + " task_procedure/7 clause, or an is_a/2 parent, in task_procedure_base.P)", sing.refusal());
        PolicySetting.Intake tour = setting.intake(new RequestForm("n01", "tour", "p02", "femaleWard", "maleWard"), 6,
                List.of());
        assertEquals("the task procedure of tour has 3 task(s), but service_plan/1 plans two locations (From, To)"
                + " per request", tour.refusal());
        // Were a Policy-Base not to say so, the setting still would not run them.
        PolicyException none = assertThrows(PolicyException.class,
                () -> setting.service(new Request(2, "sing", "n01", "p02", "femaleWard", "maleWard", null)));
        assertTrue(none.getMessage().contains("no task procedure for sing"), none.getMessage());
        PolicyException three = assertThrows(PolicyException.class,
                () -> setting.service(new Request(3, "tour", "n01", "p02", "femaleWard", "maleWard", null)));
        assertTrue(three.getMessage().contains("gives 3 task(s) for tour"), three.getMessage());
    }
}
