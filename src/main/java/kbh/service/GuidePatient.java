package kbh.service;

import java.util.List;

/** Guide patient: meet a patient at one place and lead them to another (Fig. 5.3.3-1). */
public class GuidePatient extends Service {
    /** @param tasks from the Task-Procedure Base: meet, then guide */
    public GuidePatient(Spec spec, List<ChangeLocation> tasks) {
        super(spec, tasks);
    }
}
