package kbh.web;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import kbh.server.TestServer;
import org.openqa.selenium.By;
import org.openqa.selenium.OutputType;
import org.openqa.selenium.StaleElementReferenceException;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.chrome.ChromeDriverService;
import org.openqa.selenium.chrome.ChromeOptions;
import org.openqa.selenium.support.ui.WebDriverWait;

/** A real headless Chromium on a test server's web panel, and what a person does there: log in, fill a field. */
final class PanelBrowser implements AutoCloseable {
    private static final Path CHROMIUM = Path.of("/usr/bin/chromium");
    private static final Path DRIVER = Path.of("/usr/bin/chromedriver");

    final WebDriver browser;
    final WebDriverWait wait;
    /** The panel's address: a test server's, or a child process's. */
    private final java.net.URI home;

    PanelBrowser(TestServer server) {
        this(server.uri("/"));
    }

    /** @param home the web panel's address, e.g. http://127.0.0.1:PORT/ of a kbh serve in a process of its own */
    PanelBrowser(java.net.URI home) {
        assertTrue(Files.isExecutable(CHROMIUM) && Files.isExecutable(DRIVER), "the web panel's test needs Debian's"
                + " chromium and chromium-driver: apt-get install chromium chromium-driver (./kbh test does)");
        this.home = home;
        ChromeOptions options = new ChromeOptions();
        options.setBinary(CHROMIUM.toFile());
        options.addArguments("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1280,800");
        ChromeDriverService service = new ChromeDriverService.Builder().usingDriverExecutable(DRIVER.toFile())
                .usingAnyFreePort().build();
        browser = new ChromeDriver(service, options);
        viewport(1280, 800);
        wait = new WebDriverWait(browser, Duration.ofSeconds(60));
        wait.ignoring(StaleElementReferenceException.class); // the tables are drawn anew as the robot works
    }

    /**
     * Makes the page's viewport exactly this size (a window of 1280x800 gives the page less: the window's own
     * frame takes some), as a tablet of that size shows it.
     */
    void viewport(int width, int height) {
        ((ChromeDriver) browser).executeCdpCommand("Emulation.setDeviceMetricsOverride", Map.of("width", width,
                "height", height, "deviceScaleFactor", 1, "mobile", false));
    }

    /** Saves what the viewport shows from the top of the page as target/NAME, a PNG. */
    void screenshot(String name) throws java.io.IOException {
        screenshot(name, null);
    }

    /** Saves what the viewport shows as target/NAME, scrolled until the element's end is in view (null: the top). */
    void screenshot(String name, String elementId) throws java.io.IOException {
        js("window.scrollTo(0, 0); if (arguments[0]) document.getElementById(arguments[0]).scrollIntoView({block: 'end'})",
                elementId);
        Files.copy(((ChromeDriver) browser).getScreenshotAs(OutputType.FILE).toPath(), Path.of("target", name),
                StandardCopyOption.REPLACE_EXISTING);
    }

    /** @return the result of a script run in the page */
    Object js(String script, Object... args) {
        return ((ChromeDriver) browser).executeScript(script, args);
    }

    /**
     * @return the elements of a selector a person can see, as "id" or "tag.class 'text'": by the computed style
     *     of the element and its ancestors (display, visibility) and its size on the screen, not by an attribute
     */
    @SuppressWarnings("unchecked")
    List<String> visible(String selector) {
        return (List<String>) js("""
                const seen = (el) => {
                  for (let e = el; e; e = e.parentElement) {
                    const s = getComputedStyle(e);
                    if (s.display === 'none' || s.visibility === 'hidden' || s.opacity === '0') return false;
                  }
                  const r = el.getBoundingClientRect();
                  return r.width > 0 && r.height > 0;
                };
                return [...document.querySelectorAll(arguments[0])].filter(seen).map((el) => el.id
                  || el.tagName.toLowerCase() + (el.getAttribute('class') ? '.' + el.getAttribute('class') : '') + " '"
                     + (el.textContent || '').trim().slice(0, 30) + "'");
                """, selector);
    }

    WebElement id(String id) {
        return browser.findElement(By.id(id));
    }

    void logIn(String user, String secret) {
        browser.get(home.toString());
        wait.until(d -> id("login-user").isDisplayed());
        id("login-user").clear();
        id("login-user").sendKeys(user);
        id("login-secret").sendKeys(secret);
        id("login-submit").click();
        wait.until(d -> id("panel-view").isDisplayed() && id("who").getText().startsWith(user));
    }

    void fill(String field, String value) {
        WebElement e = id(field);
        e.clear();
        e.sendKeys(value);
    }

    /** Closes a test class's browser, then its server: either may be null when the class did not get that far. */
    static void closeBoth(PanelBrowser panel, TestServer server) throws Exception {
        if (panel != null) {
            panel.close();
        }
        if (server != null) {
            server.close();
        }
    }

    @Override
    public void close() {
        browser.quit();
    }
}
