package kbh.door;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

/**
 * The questions every front-end puts to the Executive Supervisor's one door, and the one answer the hospital
 * Policy-Base gives to each, word for word. Each front-end's test asks them in this order, so the request ids
 * in the answers are the same everywhere.
 */
final class DoorQuestions {
    private DoorQuestions() {
    }

    /** Patient B. Park asks information for patient C. Lee (the thesis's own scenario, 5.3.4): accepted, id 1. */
    static final String INFO_FOR_ANOTHER = "request 1 accepted";

    /** The same patient asks guidance for another patient. */
    static final String GUIDE_FOR_ANOTHER = "p02 may not request guidePatient for p03: a patient may request services"
            + " only for themselves (rule access_policy:patients_ask_for_themselves)";

    /** The patient starts the robot. */
    static final String PATIENT_STARTS = "p02 may not start: only the ward's staff (doctors, nurses, the manager, the"
            + " operator) may start the robot (rule access_policy:no_rule_allows)";

    /** A nurse asks for medicine twice (the second time To is the place's id, 109, not its name): request 3. */
    static final String DUPLICATE = "request 2, still outstanding, asks for this already (deliverMedicine for p02 from"
            + " nursesRoom to femaleWard); cancel it first to ask again";

    /** A typo'd service word. */
    static final String TYPO = "unknown service 'guidPatient': did you mean guidePatient? The robot provides"
            + " guidePatient, deliverMedicine, provideInfo, deliverObject";

    /** The answers, in the order they are asked. */
    static final List<String> REFUSALS = List.of(GUIDE_FOR_ANOTHER, PATIENT_STARTS, DUPLICATE, TYPO);

    /** @return the sentence of an HTTP refusal, after checking its status */
    static String refused(kbh.server.TestServer.Reply r, int status) {
        org.junit.jupiter.api.Assertions.assertEquals(status, r.status(), r.raw());
        return r.body().get("error").asText();
    }

    /** Asserts that what a front-end showed holds every answer, each exactly once. */
    static void assertAnswered(String shown) {
        assertTrue(shown.contains(INFO_FOR_ANOTHER), "the thesis's request was not accepted:\n" + shown);
        for (String answer : REFUSALS) {
            int first = shown.indexOf(answer);
            assertTrue(first >= 0, "missing the answer\n  " + answer + "\nin:\n" + shown);
            assertTrue(shown.indexOf(answer, first + 1) < 0, "said twice: " + answer + "\nin:\n" + shown);
        }
    }
}
