package kbh.testing;

import net.jqwik.api.lifecycle.AroundPropertyHook;
import net.jqwik.api.lifecycle.PropagationMode;
import net.jqwik.api.lifecycle.PropertyExecutionResult;
import net.jqwik.api.lifecycle.PropertyExecutor;
import net.jqwik.api.lifecycle.PropertyLifecycleContext;

/**
 * How hard the property tests fuzz: in the normal suite each property runs the
 * tries its annotation names from a fixed seed, so {@code ./kbh test} is the
 * same run every time and stays within its time budget; {@code mvn test -Pfuzz}
 * sets {@code kbh.fuzz.factor} (tries multiplied) and random seeds, which jqwik
 * prints in its report so that a failure can be replayed with
 * {@code -Dkbh.fuzz.seed=SEED}.
 *
 * <p>Put {@code @AddLifecycleHook(FuzzBudget.class)} on a class of properties.
 */
public final class FuzzBudget implements AroundPropertyHook {
    /** The seed of the normal suite: any fixed number does; this one is the date the fuzzing was added. */
    static final String FIXED_SEED = "20261215";

    /** @return the multiplier of every property's tries: 1 in the normal suite */
    public static int factor() {
        String f = System.getProperty("kbh.fuzz.factor", "1").strip();
        try {
            return Math.max(1, Integer.parseInt(f));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("kbh.fuzz.factor must be a whole number, not '" + f + "'");
        }
    }

    /** Put on a class, the hook reaches every property in it. */
    @Override
    public PropagationMode propagateTo() {
        return PropagationMode.ALL_DESCENDANTS;
    }

    /** Only properties: an {@code @Example} runs once whatever the budget. */
    @Override
    public boolean appliesTo(java.util.Optional<java.lang.reflect.AnnotatedElement> element) {
        return element.map(e -> e.isAnnotationPresent(net.jqwik.api.Property.class)).orElse(false);
    }

    @Override
    public PropertyExecutionResult aroundProperty(PropertyLifecycleContext context, PropertyExecutor property) {
        int tries = context.attributes().tries().orElse(100);
        context.attributes().setTries(tries * factor());
        String seed = System.getProperty("kbh.fuzz.seed", "").strip();
        if (!seed.isEmpty()) {
            context.attributes().setSeed(seed);
        } else if (factor() == 1) {
            context.attributes().setSeed(FIXED_SEED);
        }
        return property.execute();
    }
}
