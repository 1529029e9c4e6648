package kbh.planner;

import kbh.planner.hospital.HospitalUser;
import kbh.planner.hospital.ServiceRequest;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.Person;
import org.jpl7.Atom;
import org.jpl7.Compound;
import org.jpl7.Integer;
import org.jpl7.Term;

/**
 * The EDB facts of the domain records, and the records read back from facts:
 * the one place where a record meets a JPL term, so the records themselves
 * stay plain Java and no layer above the KB Planner sees Prolog.
 */
public final class Facts {
    private Facts() {
    }

    /** @return the service_request/6 fact */
    public static Term of(ServiceRequest r) {
        return new Compound("service_request", new Term[] {new Integer(r.id()), new Atom(r.service()),
            new Atom(r.requestedBy()), new Atom(r.requestedFor()), new Atom(r.from()), new Atom(r.to())});
    }

    /** @return the object/5 fact */
    public static Term of(DeliveryObject o) {
        return new Compound("object", new Term[] {new Integer(o.id()), new Atom(o.category()), new Atom(o.receiver()),
            new Integer(o.confidential() ? 1 : 0), new Integer(o.urgent() ? 1 : 0)});
    }

    /** @return the person/6 fact */
    public static Term of(Person p) {
        return new Compound("person", new Term[] {new Atom(p.id()), new Atom(p.name()), new Atom(p.designation()),
            new Integer(p.employmentStart()), new Integer(p.room()), new Atom(p.attendance())});
    }

    /** @return the user/5 fact */
    public static Term of(HospitalUser u) {
        return new Compound("user", new Term[] {new Atom(u.id()), new Atom(u.name()), new Atom(u.category()),
            new Atom(u.designation()), new Atom(u.office())});
    }

    /** @return the person of a person/6 fact */
    public static Person person(Term t) {
        return new Person(Terms.text(t.arg(1)), Terms.text(t.arg(2)), Terms.text(t.arg(3)), t.arg(4).longValue(),
                t.arg(5).longValue(), Terms.text(t.arg(6)));
    }

    /** @return the user of a user/5 fact */
    public static HospitalUser user(Term t) {
        return new HospitalUser(Terms.text(t.arg(1)), Terms.text(t.arg(2)), Terms.text(t.arg(3)),
                Terms.text(t.arg(4)), Terms.text(t.arg(5)));
    }

    /** @return the request of a service_request/6 fact */
    public static ServiceRequest request(Term t) {
        return new ServiceRequest(t.arg(1).longValue(), Terms.text(t.arg(2)), Terms.text(t.arg(3)),
                Terms.text(t.arg(4)), Terms.text(t.arg(5)), Terms.text(t.arg(6)));
    }

    /** @return the object of an object/5 fact */
    public static DeliveryObject object(Term t) {
        return new DeliveryObject(t.arg(1).longValue(), Terms.text(t.arg(2)), Terms.text(t.arg(3)),
                t.arg(4).intValue() == 1, t.arg(5).intValue() == 1);
    }
}
