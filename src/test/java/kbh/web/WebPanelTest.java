package kbh.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import kbh.server.TestServer;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.openqa.selenium.By;
import org.openqa.selenium.Keys;
import org.openqa.selenium.StaleElementReferenceException;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.interactions.Actions;
import org.openqa.selenium.interactions.WheelInput;
import org.openqa.selenium.support.ui.Select;
import org.openqa.selenium.support.ui.WebDriverWait;

/**
 * The web HRI panel in a real browser: Debian's headless Chromium through its
 * chromedriver and Selenium, on a real kbh serve, at 1280x800. Logged out, no
 * element of the panel shows (by computed style and size). A nurse logs in,
 * asks for a medicine delivery, asks again from the keyboard alone, cancels
 * after a Yes, schedules (the new order said once, each step with its why),
 * reads the map's labels, zooms, starts the robot, sees its marker move,
 * brakes, sees it stand still, releases, and sees the request completed; a
 * patient then finds no other patient on the page and only the actions the
 * access policy gives a patient.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class WebPanelTest {
    private static TestServer server;
    private static PanelBrowser panel;
    private static WebDriver browser;
    private static WebDriverWait wait;

    @BeforeAll
    static void start() throws Exception {
        server = new TestServer(Files.createTempDirectory("kbh-web-panel"), "--speed", "8");
        String manager = server.manager();
        String nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");
        server.addAndLogin(manager, "p02", "patient-secret-2");
        // Another patient's request, which p02's panel must not show.
        assertEquals(201, server.post("/api/requests", nurse, "{\"service\":\"provideInfo\",\"for\":\"p03\","
                + "\"from\":\"femaleWard\",\"to\":\"vipCabin\"}").status());
        panel = new PanelBrowser(server);
        browser = panel.browser;
        wait = panel.wait;
    }

    @AfterAll
    static void stop() throws Exception {
        PanelBrowser.closeBoth(panel, server);
    }

    private static WebElement id(String id) {
        return panel.id(id);
    }

    private static void logIn(String user, String secret) {
        panel.logIn(user, secret);
    }

    private static void fill(String field, String value) {
        panel.fill(field, value);
    }

    private static double[] robotAt() {
        WebElement r = id("robot");
        String x = r.getAttribute("data-x");
        String y = r.getAttribute("data-y");
        return x == null || x.isEmpty() ? null : new double[] {Double.parseDouble(x), Double.parseDouble(y)};
    }

    private static int requestsOnRecord() throws Exception {
        return server.get("/api/requests", server.manager()).body().size();
    }

    /** Every element of the panel, the ones in the header only a logged-in user has, and the panel's own. */
    static final String PANEL = "#panel-view, #panel-view *, #release, #logout";

    @Test
    @Order(1)
    void loggedOutNothingOfThePanelShowsAndALogInClearsTheLogInFirst() {
        browser.get(server.uri("/").toString());
        wait.until(d -> id("login-user").isDisplayed());
        assertEquals(List.of(), panel.visible(PANEL), "shown before log-in");
        assertEquals(List.of("brake"), panel.visible("#brake"), "the brake is on every view");
        id("brake").click();
        wait.until(d -> id("login-error").getText().startsWith("log in first"));
        logIn("n01", "nurse-secret-1");
        assertEquals("", text("login-error"), "the log-in's 'log in first' stays");
        assertEquals("", text("cmd-said"));
        assertFalse(panel.visible("#map, #request-form, #cmd-start").isEmpty(), "the panel does not show");
        id("logout").click();
        wait.until(d -> id("login-view").isDisplayed());
        assertEquals(List.of(), panel.visible(PANEL), "shown after log-out");
        assertEquals("", panel.js("return document.querySelector('#requests tbody').textContent"),
                "the requests of the last user stay on the page");
    }

    /** @return an element's text as the page holds it, shown or not */
    private static String text(String id) {
        return ((String) panel.js("return document.getElementById(arguments[0]).textContent", id)).trim();
    }

    private static long refreshes() {
        String r = id("plan").getAttribute("data-refreshes");
        return r == null || r.isEmpty() ? 0 : Long.parseLong(r);
    }

    /**
     * Has the page ask the server again this many times (each refresh redraws the lists) and waits for the answers:
     * the panel asks only after an event or its own action, never on a timer, so a test that wants the lists read
     * again asks for it.
     */
    private static void awaitRefreshes(int more) {
        long from = refreshes();
        for (int i = 0; i < more; i++) {
            panel.js("return refresh()"); // WebDriver waits for the promise
        }
        wait.until(d -> refreshes() >= from + more);
    }

    private static long poses() {
        return Long.parseLong(id("robot").getAttribute("data-poses"));
    }

    /** Waits until the map has drawn this many more poses (ten a second). */
    private static void awaitPoses(int more) {
        long from = poses();
        wait.until(d -> poses() >= from + more);
    }

    private static String activeId() {
        return (String) panel.js("return document.activeElement.id");
    }

    /** The place labels as drawn: how many are shown, their size on the screen, what they cover. */
    @SuppressWarnings("unchecked")
    static Map<String, Object> labels() {
        return (Map<String, Object>) panel.js("""
                const near = 1; // px: a label that touches a wall is not on it
                const hit = (a, b) => a.x + near < b.right && b.x + near < a.right && a.y + near < b.bottom
                  && b.y + near < a.bottom;
                const walls = [...document.querySelectorAll('#walls rect')].map((r) => r.getBoundingClientRect());
                const all = [...document.querySelectorAll('#labels g.label')];
                const shown = all.filter((g) => g.dataset.shown === 'true');
                const px = shown.map((g) => {
                  const t = g.querySelector('text');
                  return parseFloat(getComputedStyle(t).fontSize) * t.getScreenCTM().a;
                });
                const boxes = shown.map((g) => g.getBoundingClientRect());
                const onLabels = [];
                boxes.forEach((a, i) => boxes.forEach((b, j) => {
                  if (i < j && hit(a, b)) onLabels.push(shown[i].dataset.place + '/' + shown[j].dataset.place);
                }));
                const onWalls = shown.filter((g, i) => walls.some((w) => hit(boxes[i], w))).map((g) => g.dataset.place);
                return { places: all.length, shown: shown.length, minPx: px.length ? Math.min(...px) : 0,
                  minHeight: boxes.length ? Math.min(...boxes.map((b) => b.height)) : 0,
                  onLabels, onWalls, zoom: document.getElementById('map').dataset.zoom };
                """);
    }

    @Test
    @Order(2)
    void aNurseRequestsMedicineWatchesTheRobotBrakesReleasesAndSeesItCompleted() throws Exception {
        logIn("n01", "nurse-secret-1");
        // Every time the plan's live region is written, what it says then (a screen reader says each write).
        panel.js("window.kbhSaid = []; const said = document.getElementById('plan-said'); new MutationObserver(() =>"
                + " window.kbhSaid.push(said.textContent)).observe(said, {childList: true, characterData: true,"
                + " subtree: true})");
        wait.until(d -> id("state").getText().equals("Waiting for Start"));
        // Nothing happens: the panel asks nothing (no polling) while the robot's poses keep coming on the stream.
        wait.until(d -> refreshes() > 0);
        long asked = refreshes();
        awaitPoses(25);
        assertEquals(asked, refreshes(), "the panel asked the server again with nothing changed");
        // Every field of the form is named by its label (a screen reader says it; a click on it focuses it).
        assertEquals(List.of(), panel.js("return [...document.querySelectorAll('#request-form input, #request-form"
                + " select')].filter((f) => f.offsetParent && !f.labels.length).map((f) => f.id)"));
        new Select(id("rq-service")).selectByValue("deliverMedicine");
        fill("rq-for", "p02");
        fill("rq-from", "nursesRoom");

        // Bad input: the server's sentence beside the form, and never two requests.
        int before = requestsOnRecord();
        fill("rq-to", "femalWard");
        new Actions(browser).doubleClick(id("rq-submit")).perform();
        wait.until(d -> id("rq-error").getText().contains("femalWard"));
        id("rq-to").clear();
        id("rq-submit").click();
        wait.until(d -> id("rq-error").getText().contains("the request has no 'to'"));
        assertEquals(before, requestsOnRecord(), "a refused form left a request");

        fill("rq-to", "femaleWard");
        assertEquals("", id("rq-error").getText(), "the refusal stays while the form is corrected");
        new Actions(browser).doubleClick(id("rq-submit")).perform();
        wait.until(d -> id("rq-done").getText().matches("request \\d+ accepted"));
        long mine = Long.parseLong(id("rq-done").getText().replaceAll("\\D", ""));
        awaitRefreshes(2); // a second POST of the double click, had there been one, is answered by now
        assertEquals(before + 1, requestsOnRecord(), "a double click made other than one request");
        wait.until(d -> !browser.findElements(By.cssSelector("#requests tr[data-id='" + mine + "']")).isEmpty());
        assertEquals(true, panel.js("const e = new Event('beforeunload', {cancelable: true});"
                + " window.dispatchEvent(e); return e.defaultPrevented"), "leaving with work outstanding asks nothing");

        long typed = requestByKeyboard();
        cancelAsksFirst(typed);

        id("cmd-schedule").click();
        wait.until(d -> id("notice").isDisplayed() && id("notice").getText().contains("Service plan generated"));
        wait.until(d -> id("plan-said").getText().startsWith("New order: request "));
        // The lists are drawn anew on every refresh: read them inside waits (which retry), or in one script call.
        wait.until(d -> (Boolean) panel.js("const s = [...document.querySelectorAll('#plan li')];"
                + " return s.length > 0 && s.every((li) => li.querySelector('.why') && li.querySelector('.why')"
                + ".textContent.trim().length > 0)"));
        awaitRefreshes(2);
        planChangesWereSaidOnceEach();

        labelsAreLegibleAndZoom();

        wait.until(d -> robotAt() != null);
        long poses = poses();
        long t0 = System.nanoTime();
        awaitPoses(10);
        double perSecond = (poses() - poses) / ((System.nanoTime() - t0) / 1e9);
        assertTrue(perSecond >= 5, "the map moved " + perSecond + " times a second, not 5 or more");
        double[] at = robotAt();
        id("cmd-start").click();
        wait.until(d -> id("state").getText().equals("In service"));
        wait.until(d -> {
            double[] now = robotAt();
            return Math.hypot(now[0] - at[0], now[1] - at[1]) > 0.5;
        });
        wait.until(d -> !id("route").getAttribute("points").isBlank());
        panel.screenshot("panel-nurse.png");

        // The keyboard brakes (Escape), from anywhere on the page.
        id("events-title").click();
        new Actions(browser).sendKeys(Keys.ESCAPE).perform();
        wait.until(d -> id("state").getText().equals("Braked"));
        awaitPoses(3); // the pose in flight when the brake came
        double[] braked = robotAt();
        awaitPoses(15); // 1.5 s of poses
        double[] still = robotAt();
        assertTrue(Math.hypot(still[0] - braked[0], still[1] - braked[1]) < 0.02,
                "the robot moved while braked: " + List.of(braked[0], braked[1]) + " -> " + List.of(still[0], still[1]));

        id("release").click();
        wait.until(d -> id("state").getText().equals("In service"));
        new WebDriverWait(browser, Duration.ofSeconds(120)).ignoring(StaleElementReferenceException.class)
                .until(d -> "completed".equals(
                browser.findElement(By.cssSelector("#requests tr[data-id='" + mine + "']")).getAttribute("data-state")));
        assertTrue(browser.findElements(By.cssSelector("#events li")).size() > 3, "no events in the log");
    }

    /**
     * A request from the keyboard alone: Tab from field to field in the order they are read, Enter sends it.
     *
     * @return its id
     */
    private static long requestByKeyboard() {
        for (String f : List.of("rq-for", "rq-from", "rq-to")) {
            id(f).clear();
        }
        new Select(id("rq-service")).selectByValue("provideInfo");
        panel.js("document.getElementById('rq-service').focus()");
        List<String> path = new java.util.ArrayList<>();
        for (String value : List.of("p04", "maleWard", "vipCabin")) {
            new Actions(browser).sendKeys(Keys.TAB).perform();
            path.add(activeId());
            new Actions(browser).sendKeys(value).perform();
        }
        assertEquals(List.of("rq-for", "rq-from", "rq-to"), path, "Tab does not go from field to field");
        String last = id("rq-done").getText();
        new Actions(browser).sendKeys(Keys.ENTER).perform();
        wait.until(d -> !id("rq-done").getText().equals(last) && id("rq-done").getText().matches("request \\d+ accepted"));
        return Long.parseLong(id("rq-done").getText().replaceAll("\\D", ""));
    }

    /** Cancel asks "Cancel request N? Yes / No"; No keeps the request, Yes withdraws it. */
    private static void cancelAsksFirst(long id) throws Exception {
        String row = "#requests tr[data-id='" + id + "'] ";
        wait.until(d -> !d.findElements(By.cssSelector(row + "[data-key='cancel-" + id + "']")).isEmpty());
        press(row + "[data-key='cancel-" + id + "']");
        wait.until(d -> d.findElement(By.cssSelector(row + ".confirm")).getText().startsWith("Cancel request " + id
                + "?"));
        assertEquals("no-" + id, panel.js("return document.activeElement.dataset.key"), "the question's No has no focus");
        awaitRefreshes(1); // the question outlives the page's redrawing of the rows
        assertFalse(browser.findElements(By.cssSelector(row + ".confirm")).isEmpty(), "the question went away");
        assertEquals("accepted", stateOnRecord(id), "a Cancel not yet confirmed cancelled the request");
        press(row + "[data-key='no-" + id + "']");
        wait.until(d -> !d.findElements(By.cssSelector(row + "[data-key='cancel-" + id + "']")).isEmpty());
        assertEquals("accepted", stateOnRecord(id), "No cancelled the request");
        press(row + "[data-key='cancel-" + id + "']");
        press(row + "[data-key='yes-" + id + "']");
        wait.until(d -> "cancelled".equals(d.findElement(By.cssSelector("#requests tr[data-id='" + id + "']"))
                .getAttribute("data-state")));
        assertEquals("cancelled", stateOnRecord(id));
    }

    /** Clicks what the selector finds, once it is there (the rows are drawn anew when a request changes). */
    private static void press(String css) {
        wait.until(d -> {
            d.findElement(By.cssSelector(css)).click();
            return true;
        });
    }

    private static String stateOnRecord(long id) throws Exception {
        for (com.fasterxml.jackson.databind.JsonNode q : server.get("/api/requests", server.manager()).body()) {
            if (q.get("id").asLong() == id) {
                return q.get("state").asText();
            }
        }
        return null;
    }

    /**
     * The plan's live region said each new order once: no two writes in a row say the same, the last says the
     * order on the page now, and the refreshes between changes wrote nothing.
     */
    private static void planChangesWereSaidOnceEach() {
        @SuppressWarnings("unchecked")
        List<String> said = (List<String>) panel.js("return window.kbhSaid");
        @SuppressWarnings("unchecked")
        List<Object> order = (List<Object>) panel.js("return [...document.querySelectorAll('#plan li')]"
                + ".map((li) => 'request ' + li.dataset.id)");
        System.out.println("[WebPanelTest] the plan's live region said: " + said);
        assertFalse(said.isEmpty(), "no change of the plan was said");
        for (int i = 1; i < said.size(); i++) {
            assertFalse(said.get(i).equals(said.get(i - 1)), "said twice in a row: " + said);
        }
        assertEquals("New order: " + String.join(", then ", order.stream().map(String::valueOf).toList()) + ".",
                said.get(said.size() - 1), "the last thing said is not the plan shown");
        long writes = said.size();
        awaitRefreshes(2);
        assertEquals(writes, ((List<?>) panel.js("return window.kbhSaid")).size(), "a refresh said the plan again");
    }

    /** Labels of at least 11 px on the screen, on no other label and no wall; the map zooms by button and wheel. */
    private static void labelsAreLegibleAndZoom() {
        Map<String, Object> whole = labels();
        System.out.println("[WebPanelTest] labels of the whole floor at 1280x800: " + whole);
        assertTrue(((Number) whole.get("minPx")).doubleValue() >= 11, "labels under 11 px: " + whole);
        assertEquals(List.of(), whole.get("onLabels"), "labels on labels: " + whole);
        assertEquals(List.of(), whole.get("onWalls"), "labels on walls: " + whole);
        assertTrue(((Number) whole.get("shown")).intValue() * 2 >= ((Number) whole.get("places")).intValue(),
                "fewer than half of the places are labelled: " + whole);
        id("zoom-in").click();
        wait.until(d -> Double.parseDouble(id("map").getAttribute("data-zoom")) > 1.4);
        Map<String, Object> closer = labels();
        assertTrue(((Number) closer.get("minPx")).doubleValue() >= 11 && ((Number) closer.get("shown")).intValue() > 0,
                "zoomed in: " + closer);
        assertEquals(List.of(), closer.get("onLabels"), "zoomed in, labels on labels: " + closer);
        double zoom = Double.parseDouble(id("map").getAttribute("data-zoom"));
        new Actions(browser).scrollFromOrigin(WheelInput.ScrollOrigin.fromElement(id("map")), 0, -200).perform();
        wait.until(d -> Double.parseDouble(id("map").getAttribute("data-zoom")) > zoom);
        id("zoom-all").click();
        wait.until(d -> id("map").getAttribute("data-zoom").equals("1.00"));
    }

    @Test
    @Order(3)
    void aPatientFindsNoOtherPatientOnThePage() throws Exception {
        String nurse = server.login("n01", "nurse-secret-1");
        long byNurse = server.post("/api/requests", nurse, "{\"service\":\"deliverMedicine\",\"for\":\"p02\","
                + "\"from\":\"nursesRoom\",\"to\":\"femaleWard\"}").body().get("id").asLong();
        long own = server.post("/api/requests", server.login("p02", "patient-secret-2"), "{\"service\":\"provideInfo\","
                + "\"for\":\"p02\",\"from\":\"femaleWard\",\"to\":\"maleWard\"}").body().get("id").asLong();
        id("logout").click();
        wait.until(d -> id("login-view").isDisplayed());
        logIn("p02", "patient-secret-2");
        wait.until(d -> !browser.findElements(By.cssSelector("#requests tbody tr")).isEmpty());
        @SuppressWarnings("unchecked")
        List<List<String>> rows = (List<List<String>>) ((ChromeDriver) browser).executeScript(
                "return [...document.querySelectorAll('#requests tbody tr')]"
                + ".map(tr => [...tr.cells].map(td => td.textContent));");
        assertFalse(rows.isEmpty());
        for (List<String> cells : rows) {
            assertTrue(cells.get(2).equals("p02") || cells.get(3).equals("p02"), "p02 sees another patient's request: "
                    + cells);
        }
        // Cancel only where the Policy-Base lets p02: their own request, not the nurse's for them.
        wait.until(d -> !browser.findElements(By.cssSelector("#requests tr[data-id='" + own + "'] button")).isEmpty());
        assertFalse(browser.findElements(By.cssSelector("#requests tr[data-id='" + byNurse + "']")).isEmpty(),
                "p02 does not see the nurse's request for them");
        assertTrue(browser.findElements(By.cssSelector("#requests tr[data-id='" + byNurse + "'] button")).isEmpty(),
                "p02 is offered to cancel the nurse's request");
        String page = id("panel-view").getText();
        for (String other : List.of("p01", "p03", "p04", "p05", "C. Lee")) {
            assertFalse(page.contains(other), "p02's page names " + other + ":\n" + page);
        }
        // The page offers what the access policy lets p02 do: the brake and requests, no other command, no plan.
        assertEquals(List.of("brake"), panel.visible("#brake, #release, #cmd-schedule, #cmd-start, #cmd-stop"));
        assertEquals(List.of(), panel.visible("#commands-card, #plan-card"));
        assertFalse(panel.visible("#request-form").isEmpty(), "p02 may request, and sees no form");
        panel.screenshot("panel-patient.png");
    }

    @Test
    @Order(4)
    void onAPhoneTheBrakeIsThereAndNothingSpillsSideways() throws Exception {
        panel.viewport(390, 844);
        wait.until(d -> id("brake").isDisplayed());
        long width = (Long) ((ChromeDriver) browser).executeScript("return document.documentElement.scrollWidth");
        long view = (Long) ((ChromeDriver) browser).executeScript("return window.innerWidth");
        assertTrue(width <= view, "the page is " + width + " px wide on a " + view + " px screen");
        WebElement brake = id("brake");
        assertTrue(brake.getRect().getX() >= 0 && brake.getRect().getX() + brake.getRect().getWidth() <= view,
                "the brake is off the screen: " + brake.getRect());
        panel.screenshot("web-panel-phone.png");
    }
}
