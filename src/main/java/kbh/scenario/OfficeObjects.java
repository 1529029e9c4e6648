package kbh.scenario;

import java.util.List;
import kbh.planner.office.DeliveryObject;

/** Parses a scenario's {@code at T object ID CATEGORY RECEIVER CONFIDENTIAL URGENT} line. */
final class OfficeObjects {
    private OfficeObjects() {
    }

    static DeliveryObject parse(ScenarioAction a) {
        List<String> w = a.args();
        if (w.get(0).startsWith("-")) {
            throw new ScenarioFileException(a.where() + ": object id must not be negative, got " + w.get(0));
        }
        if (w.get(0).matches("0+")) {
            // An id 0 would be numbered by the supervisor and take another object's id.
            throw new ScenarioFileException(a.where() + ": object ids are numbered from 1, got " + w.get(0));
        }
        try {
            return new DeliveryObject(Long.parseLong(w.get(0)), w.get(1), w.get(2), flag(w.get(3), a), flag(w.get(4), a));
        } catch (NumberFormatException e) {
            throw new ScenarioFileException(a.where() + ": object id must be a number, got '" + w.get(0) + "'");
        }
    }

    private static boolean flag(String s, ScenarioAction a) {
        if (s.equals("1") || s.equalsIgnoreCase("yes")) {
            return true;
        }
        if (s.equals("0") || s.equalsIgnoreCase("no")) {
            return false;
        }
        throw new ScenarioFileException(a.where() + ": confidential and urgent are 1 or 0, got '" + s + "'");
    }
}
