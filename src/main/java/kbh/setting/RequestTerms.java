package kbh.setting;

import java.util.List;
import kbh.planner.Terms;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
import org.jpl7.Atom;
import org.jpl7.Compound;
import org.jpl7.Term;

/**
 * Requests as the setting contract takes them (setting_contract.P): {@code request(Id, Service, By, For, From, To,
 * Item)} and a form as {@code form(...)} of the same fields, {@code none} for a field not given, Item
 * {@code item(Category, Confidential, Urgent)}. The one place where a request meets a term.
 */
final class RequestTerms {
    private static final Atom NONE = new Atom("none");

    private RequestTerms() {
    }

    /** @return the request as a request/7 term */
    static Term of(Request r) {
        return new Compound("request", new Term[] {Terms.integer(r.id()), atom(r.service()), atom(r.requestedBy()),
            atom(r.requestedFor()), atom(r.from()), atom(r.to()), item(r.item())});
    }

    /** @return the requests as a Prolog list of request/7 terms */
    static Term list(List<Request> rs) {
        return org.jpl7.Util.termArrayToList(rs.stream().map(RequestTerms::of).toArray(Term[]::new));
    }

    /** @return the form as a form/7 term, its places as the world names them */
    static Term form(RequestForm f, long id, String from, String to) {
        return new Compound("form", new Term[] {Terms.integer(id), atom(f.service()), atom(f.requestedBy()),
            atom(f.requestedFor()), atom(from), atom(to), item(f.item())});
    }

    /** @return the request of a request/7 term */
    static Request request(Term t) {
        Term item = t.arg(7);
        Request.Item it = item.hasFunctor("item", 3) ? new Request.Item(Terms.text(item.arg(1)),
                item.arg(2).name().equals("true"), item.arg(3).name().equals("true")) : null;
        return new Request(t.arg(1).longValue(), Terms.text(t.arg(2)), Terms.text(t.arg(3)), text(t.arg(4)),
                text(t.arg(5)), text(t.arg(6)), it);
    }

    /** @return the text of a term, or null for none */
    static String text(Term t) {
        return t.isAtom() && t.name().equals("none") ? null : Terms.text(t);
    }

    private static Term atom(String s) {
        return s == null || s.isBlank() ? NONE : new Atom(s);
    }

    private static Term item(Request.Item i) {
        if (i == null) {
            return NONE;
        }
        return new Compound("item", new Term[] {new Atom(i.category() == null ? "" : i.category()),
            new Atom(String.valueOf(i.confidential())), new Atom(String.valueOf(i.urgent()))});
    }
}
