package kbh.service;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The class of a service is found along its is-a chain from the Task-Procedure Base's kinds, not by a list. */
class ServiceProviderTest {
    private static final List<ChangeLocation> TASKS = List.of(new ChangeLocation("a", "go", null));

    private static Class<?> made(String... chain) {
        return ServiceProvider.make(new Service.Spec(1, chain[0], chain[0], "n01", "p02"), List.of(chain), TASKS)
                .getClass();
    }

    @Test
    void theNearestKindWithAClassOfItsOwnMakesTheService() {
        assertEquals(DeliverMedicine.class, made("deliverMedicine", "deliverObject"));
        assertEquals(DeliverObject.class, made("fetchLinen", "deliverObject"), "a KBA's service runs as its parent");
        assertEquals(GuidePatient.class, made("guidePatient"));
        assertEquals(ProvideInfo.class, made("provideInfo"));
    }

    @Test
    void aKindWithoutAServiceClassRunsAsPlainTasks() {
        assertEquals(Service.class, made("sing"));
        assertEquals(Service.class, made("visit"), "kbh.service.Visit is no service");
        assertEquals(Service.class, made("service"));
        assertEquals(Service.class, made("Deliver object"));
    }
}
