package kbh.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import kbh.server.ServeChild;
import kbh.server.TestServer;
import kbh.server.store.PostgresCluster;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.openqa.selenium.By;

/**
 * The web panel of a fleet whose robots run in processes of their own on one PostgreSQL database, in a real
 * headless Chromium on r1's server: the map and the robots card show r2 too, as r2's process wrote it, and r2's
 * brake on r1's panel brakes r2 in its own process.
 */
class SharedFleetWebPanelTest {
    @Test
    void r1sPanelShowsAndBrakesR2() throws Exception {
        try (PostgresCluster pg = new PostgresCluster()) {
            String url = pg.newDatabase();
            String world = KbhHome.worlds().resolve("hospital-fleet.world").toString();
            ServeChild r1 = null;
            ServeChild r2 = null;
            try {
                r1 = new ServeChild(List.of("--store", url, "--robot", "r1", "--world", world, "--kind", "hospital",
                        "--port", "0", "--speed", "1"));
                r2 = new ServeChild(List.of("--store", url, "--robot", "r2", "--world", world, "--kind", "hospital",
                        "--port", "0", "--speed", "1"));
                String manager = r1.call("POST", "/api/login", null, "{\"user\":\"manager\",\"secret\":\"" + r1.secret
                        + "\"}").body().get("token").asText();
                assertEquals(201, r1.call("POST", "/api/users", manager, "{\"user\":\"n01\",\"secret\":"
                        + "\"nurse-secret-1\"}").status());
                String nurseAtR2 = r2.call("POST", "/api/login", null, "{\"user\":\"n01\",\"secret\":"
                        + "\"nurse-secret-1\"}").body().get("token").asText();
                try (PanelBrowser panel = new PanelBrowser(java.net.URI.create("http://127.0.0.1:" + r1.port + "/"))) {
                    panel.logIn("n01", "nurse-secret-1");
                    // r2 on r1's map and in its robots card, once r2's process has written itself (every 0.4 s).
                    panel.wait.until(d -> panel.visible("#fleet g.robot").size() == 2);
                    assertEquals(List.of("r1", "r2"), panel.js("return [...document.querySelectorAll('#fleet"
                            + " g.robot')].map((g) => g.dataset.robot)"));
                    panel.wait.until(d -> panel.visible("#robots li").size() == 2);

                    panel.browser.findElement(By.cssSelector("#robots [data-key='brake-r2']")).click();
                    panel.wait.until(d -> panel.id("robots-said").getText().equals("r2: braked"));
                    TestServer.Reply own = r2.call("GET", "/api/robot", nurseAtR2, null);
                    assertEquals("BRAKED", own.body().get("state").asText(), "r2's own server: " + own.raw());
                    // r1's panel hears of it from the pose events, which carry r2's state as its process wrote it.
                    panel.wait.until(d -> "BRAKED".equals(panel.browser.findElement(By.cssSelector(
                            "#robots li[data-robot='r2']")).getAttribute("data-state")));
                    assertTrue(!"BRAKED".equals(panel.browser.findElement(By.cssSelector(
                            "#robots li[data-robot='r1']")).getAttribute("data-state")), "r1 braked with r2");
                    panel.screenshot("panel-shared-fleet.png");
                }
            } finally {
                for (ServeChild c : new ServeChild[] {r1, r2}) {
                    if (c != null) {
                        c.kill();
                    }
                }
            }
        }
    }
}
