package kbh.scenario;

import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;

/**
 * Who is in, as a scenario's {@code absent}, {@code arrive} and {@code leave} lines change it: the Policy-Base's
 * own attendance facts, so that the next plan and every execution-time policy (the office's can_receive/1 at a
 * retry, the hospital's missing_at_task/5 on arrival) see the change. In the office attendance is the
 * person/6 fact's last column ('Present' or 'Absent'); in the hospital it is attendance:absent/1.
 */
abstract class Attendance {
    /** @return true when the Policy-Base knows this person, whose attendance can then change */
    abstract boolean knows(String id);

    /** @return the change of the Policy-Base's facts, to be run on the planner thread (a KB Planner call) */
    abstract Runnable change(String id, boolean present);

    /** @return the timeline's sentence for the change */
    abstract String text(String id, boolean present);

    /** The office: the person database's attendance column. */
    static Attendance office(OfficePlanner planner) {
        return new Attendance() {
            private final List<Person> atStart = planner.persons();

            @Override
            boolean knows(String id) {
                return atStart.stream().anyMatch(p -> p.id().equals(id));
            }

            @Override
            Runnable change(String id, boolean present) {
                return () -> planner.setPersons(planner.persons().stream().map(p -> !p.id().equals(id) ? p
                        : new Person(p.id(), p.name(), p.designation(), p.employmentStart(), p.room(),
                                present ? "Present" : "Absent")).toList());
            }

            @Override
            String text(String id, boolean present) {
                Person p = atStart.stream().filter(x -> x.id().equals(id)).findFirst().orElseThrow();
                return "Attendance: " + p.name() + " (" + id + ") " + (present ? "arrives at" : "leaves") + " Room "
                        + p.room() + "; the person database now says '" + (present ? "Present" : "Absent") + "'";
            }
        };
    }

    /** The hospital: attendance:absent/1, which the Policy-Base asks on each arrival. */
    static Attendance hospital(HospitalPlanner planner, java.util.function.UnaryOperator<String> describe) {
        Set<String> users = new TreeSet<>(planner.users().stream().map(u -> u.id()).toList());
        return new Attendance() {
            @Override
            boolean knows(String id) {
                return users.contains(id);
            }

            @Override
            Runnable change(String id, boolean present) {
                return () -> {
                    Set<String> absent = new TreeSet<>(planner.absent());
                    if (present) {
                        absent.remove(id);
                    } else {
                        absent.add(id);
                    }
                    planner.setAbsent(absent);
                };
            }

            @Override
            String text(String id, boolean present) {
                return "Attendance: " + describe.apply(id) + " (" + id + ") " + (present ? "is back; a task that"
                        + " needs them can be done" : "has left; a task that needs them fails (attendance:absent/1)");
            }
        };
    }
}
