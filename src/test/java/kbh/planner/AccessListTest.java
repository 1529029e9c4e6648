package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.List;
import kbh.testing.PolicyBaseCopy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The request list's one question of the access policy decides as each request's own question would: first rule. */
class AccessListTest {
    @Test
    void aDenyRuleBeforeAnAllowOneHidesTheRequestInTheList(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        String staff = "rule(staff_see_every_request, User, see(_, _), allow) :-";
        PolicyBaseCopy.edit(kb, "access_policy.P", staff,
                "rule(nurses_do_not_see_vips, User, see(_, p03), deny) :- role(User, nurse).\n" + staff);
        AccessPolicy access = new AccessPolicy(new KBPlanner(kb, KBPlanner.DEFAULT_TIME_LIMIT));
        List<String[]> list = List.of(new String[] {"p02", "p03"}, new String[] {"p02", "p04"});
        assertEquals(List.of(false, true), access.maySee("n01", list));
        assertEquals(List.of(access.decide("n01", "see", "p02", "p03").allowed(),
                access.decide("n01", "see", "p02", "p04").allowed()), access.maySee("n01", list));
        assertEquals(List.of(true, true), access.maySee("d01", list), "a doctor is no nurse");
    }
}
