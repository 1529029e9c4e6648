package kbh.world;

import java.util.List;

/**
 * One property value of a Stage world file: a number, a string or a {@code [ ... ]} tuple,
 * remembering where it was written so that a bad value can be reported as file:line.
 */
public record WorldValue(List<Object> items, boolean tuple, String where) {
    public WorldValue {
        items = List.copyOf(items);
    }

    /** @return the single number, or the tuple's first number */
    public double asDouble() {
        Object o = items.isEmpty() ? null : items.get(0);
        if (o instanceof Double d) {
            return d;
        }
        throw new WorldFileException(where, "expected a number, found " + describe());
    }

    /** @return the number rounded to an int */
    public int asInt() {
        return (int) Math.round(asDouble());
    }

    /** @return the string (or number written as text) */
    public String asString() {
        if (items.size() == 1 && !tuple) {
            Object o = items.get(0);
            if (o instanceof Double d && d == Math.rint(d) && Math.abs(d) < 1e15) {
                return Long.toString(d.longValue());
            }
            return o.toString();
        }
        throw new WorldFileException(where, "expected a single value, found " + describe());
    }

    /**
     * @param minLength fewer numbers than this is an error; missing ones up to the tuple's length are not filled
     * @return the tuple's numbers
     */
    public double[] asTuple(int minLength) {
        double[] out = new double[items.size()];
        for (int i = 0; i < out.length; i++) {
            if (!(items.get(i) instanceof Double d)) {
                throw new WorldFileException(where, "tuple element " + (i + 1) + " is not a number: " + describe());
            }
            out[i] = d;
        }
        if (out.length < minLength) {
            throw new WorldFileException(where, "expected a tuple of at least " + minLength + " numbers, found " + describe());
        }
        return out;
    }

    private String describe() {
        StringBuilder b = new StringBuilder(tuple ? "[" : "");
        for (int i = 0; i < items.size(); i++) {
            if (i > 0) {
                b.append(' ');
            }
            Object o = items.get(i);
            b.append(o instanceof String s ? '"' + s + '"' : o);
        }
        return b.append(tuple ? "]" : "").toString();
    }
}
