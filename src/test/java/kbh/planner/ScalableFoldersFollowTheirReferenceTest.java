package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;

/**
 * A scalable Policy-Base folder is its reference folder with a few modules rewritten: every other module
 * must be the reference's, word for word, or a change made to the reference (a new module, a new task
 * kind) would silently be missing from the scalable folder that a KBA may run instead.
 */
class ScalableFoldersFollowTheirReferenceTest {
    @Test
    void hospitalScalableDiffersFromHospitalOnlyInItsRewrittenModules() throws IOException {
        assertEquals(List.of("location_name2id.P", "sort_users_by_priority.P", "sorted_service_request.P"),
                differing("hospital", "hospital-scalable"));
    }

    @Test
    void officeScalableDiffersFromOfficeOnlyInItsRewrittenModules() throws IOException {
        assertEquals(List.of("distance_nearer.P", "plan_obj_delivery.P", "sort_by_distance.P", "sort_by_senior.P"),
                differing("office", "office-scalable"));
    }

    private static List<String> differing(String reference, String scalable) throws IOException {
        Path ref = KbhHome.policyBase(reference);
        Path copy = ref.resolveSibling(scalable);
        List<String> differ = new ArrayList<>();
        try (Stream<Path> files = Files.list(ref)) {
            for (Path f : files.filter(p -> p.toString().endsWith(".P")).sorted().toList()) {
                Path c = copy.resolve(f.getFileName());
                if (!Files.exists(c) || !Files.readString(c).equals(Files.readString(f))) {
                    differ.add(f.getFileName().toString());
                }
            }
        }
        return differ;
    }
}
