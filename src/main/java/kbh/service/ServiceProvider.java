package kbh.service;

import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The Service Provider (Fig. 5.3.3-1): makes the executive service of an accepted request. Which services exist,
 * their is-a parents and their tasks is the Task-Procedure Base's knowledge, and so is which class runs one: the
 * service's is-a chain is walked, nearest first, and the first kind that names a service class of this package
 * (deliverMedicine names {@link DeliverMedicine}, deliverObject {@link DeliverObject}) makes it. Java keeps no
 * list of the services' names: fetchLinen is-a deliverObject runs as a DeliverObject, and a kind with no class of
 * its own along the whole chain runs as a plain sequence of change-location tasks.
 */
public final class ServiceProvider {
    /** What a Task-Procedure Base kind may be to name a class: a Prolog atom of letters and digits. */
    private static final String KIND = "[a-z][A-Za-z0-9]{0,63}";
    /** The class each kind named, found once (none for a kind without a class of its own). */
    private static final Map<String, Optional<Constructor<? extends Service>>> CLASSES = new ConcurrentHashMap<>();

    private ServiceProvider() {
    }

    /**
     * @param isA the service and its is-a ancestors, nearest first, from the Task-Procedure Base
     * @param tasks the service's task procedure for this request
     * @return the service
     */
    public static Service make(Service.Spec spec, List<String> isA, List<ChangeLocation> tasks) {
        for (String kind : isA) {
            Optional<Constructor<? extends Service>> c = CLASSES.computeIfAbsent(kind, ServiceProvider::classOf);
            if (c.isPresent()) {
                try {
                    return c.get().newInstance(spec, tasks);
                } catch (InvocationTargetException e) {
                    throw e.getCause() instanceof RuntimeException r ? r : new IllegalStateException(e.getCause());
                } catch (ReflectiveOperationException e) {
                    throw new IllegalStateException("the service class of " + kind + " cannot be made", e);
                }
            }
        }
        return new Service(spec, tasks);
    }

    /** @return the constructor of the service class a kind names (deliverObject: kbh.service.DeliverObject) */
    private static Optional<Constructor<? extends Service>> classOf(String kind) {
        if (!kind.matches(KIND)) {
            return Optional.empty();
        }
        String name = ServiceProvider.class.getPackageName() + "." + Character.toUpperCase(kind.charAt(0))
                + kind.substring(1);
        try {
            Class<?> c = Class.forName(name, false, ServiceProvider.class.getClassLoader());
            if (!Service.class.isAssignableFrom(c) || c == Service.class) {
                return Optional.empty(); // a class of another kind that shares the name (Visit, TaskRef, ...)
            }
            return Optional.of(c.asSubclass(Service.class).getConstructor(Service.Spec.class, List.class));
        } catch (ClassNotFoundException | NoSuchMethodException e) {
            return Optional.empty();
        }
    }
}
