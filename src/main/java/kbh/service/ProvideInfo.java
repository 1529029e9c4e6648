package kbh.service;

import java.util.List;

/** Provide info: take notes at one place and give the information at another (Fig. 5.3.3-1). */
public class ProvideInfo extends Service {
    /** @param tasks from the Task-Procedure Base: take the notes, then provide the information */
    public ProvideInfo(Spec spec, List<ChangeLocation> tasks) {
        super(spec, tasks);
    }
}
