package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.List;
import kbh.memory.LongTermMemory;
import kbh.testing.PolicyBaseCopy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Which tasks are hand-overs is the hand-over policy's answer, not a service class's: the thesis's hospital
 * scenario remembers a hand-over at each task whose kind handover_wait/3 names (take, hand, meet:
 * HospitalMemoryTest), and one fewer when a KBA takes the patient's meeting out of the policy.
 */
class HandOverTasksFromPolicyTest {
    private static List<String> handOvers(Path memory) throws Exception {
        try (LongTermMemory ltm = LongTermMemory.open(memory)) {
            return ltm.experiences().stream().flatMap(s -> s.experience().handOvers().stream())
                    .sorted((a, b) -> Long.compare(a.simMs(), b.simMs())).map(h -> h.receiver()).toList();
        }
    }

    @Test
    void aKbaWhoTakesTheMeetingOutOfTheHandOverPolicyHasOneHandOverFewer(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        PolicyBaseCopy.edit(kb, "handover_policy.P", "wait_(guidePatient, meet, 180).", "");
        // One Policy-Base per process: the bundled folder's take, hand and meet are HospitalMemoryTest's.
        Path edited = dir.resolve("edited.sqlite");
        CliRunner second = CliRunner.run("scenario", "hospital", "--kb", kb.toString(), "--memory", edited.toString());
        assertEquals(0, second.code(), second.err());
        assertEquals(List.of("n01", "p02"), handOvers(edited), "take and hand: meet is no hand-over any more");
    }
}
