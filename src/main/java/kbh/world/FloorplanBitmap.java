package kbh.world;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;

/** A Stage floor-plan bitmap (dark pixels are walls) turned into few rectangles so the physics stays cheap. */
final class FloorplanBitmap {
    private static final int DARK = 128;
    private final boolean[][] occupied; // [row][col], row 0 at the top of the image
    private final int width;
    private final int height;

    private FloorplanBitmap(boolean[][] occupied, int width, int height) {
        this.occupied = occupied;
        this.width = width;
        this.height = height;
    }

    static FloorplanBitmap load(Path image, String where) {
        if (!Files.isRegularFile(image)) {
            throw new WorldFileException(where, "bitmap not found: " + image);
        }
        BufferedImage img;
        try {
            img = ImageIO.read(image.toFile());
        } catch (IOException e) {
            throw new WorldFileException(where, "cannot read bitmap " + image + ": " + e.getMessage(), e);
        }
        if (img == null) {
            throw new WorldFileException(where, "not an image: " + image);
        }
        int w = img.getWidth();
        int h = img.getHeight();
        boolean[][] occ = new boolean[h][w];
        for (int r = 0; r < h; r++) {
            for (int c = 0; c < w; c++) {
                int argb = img.getRGB(c, r);
                int a = argb >>> 24;
                int lum = (((argb >> 16) & 255) * 299 + ((argb >> 8) & 255) * 587 + (argb & 255) * 114) / 1000;
                occ[r][c] = a > 127 && lum < DARK;
            }
        }
        return new FloorplanBitmap(occ, w, h);
    }

    /**
     * Scales the image to {@code sizeX x sizeY} metres centred at (cx, cy), Stage style, merging
     * horizontal runs of dark pixels and then stacking identical runs of consecutive rows.
     */
    List<Box> toBoxes(double cx, double cy, double sizeX, double sizeY) {
        double sx = sizeX / width;
        double sy = sizeY / height;
        double left = cx - sizeX / 2;
        double top = cy + sizeY / 2;
        List<Box> out = new ArrayList<>();
        // open runs keyed by (start, end) column: the first row they appeared in
        Map<Long, Integer> open = new HashMap<>();
        List<long[]> order = new ArrayList<>();
        for (int r = 0; r <= height; r++) {
            Map<Long, Integer> next = new HashMap<>();
            List<long[]> nextOrder = new ArrayList<>();
            if (r < height) {
                int c = 0;
                while (c < width) {
                    if (!occupied[r][c]) {
                        c++;
                        continue;
                    }
                    int start = c;
                    while (c < width && occupied[r][c]) {
                        c++;
                    }
                    long key = ((long) start << 32) | c;
                    Integer since = open.get(key);
                    next.put(key, since == null ? r : since);
                    nextOrder.add(new long[] {key});
                }
            }
            for (long[] k : order) {
                if (!next.containsKey(k[0])) {
                    int start = (int) (k[0] >>> 32);
                    int end = (int) k[0];
                    int firstRow = open.get(k[0]);
                    double w = (end - start) * sx;
                    double h = (r - firstRow) * sy;
                    out.add(new Box(left + start * sx + w / 2, top - firstRow * sy - h / 2, w, h, 0));
                }
            }
            open = next;
            order = nextOrder;
        }
        return out;
    }
}
