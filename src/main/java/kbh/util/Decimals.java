package kbh.util;

import com.fasterxml.jackson.annotation.JacksonAnnotationsInside;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.BeanProperty;
import com.fasterxml.jackson.databind.JsonSerializer;
import com.fasterxml.jackson.databind.SerializerProvider;
import com.fasterxml.jackson.databind.annotation.JsonSerialize;
import com.fasterxml.jackson.databind.ser.ContextualSerializer;
import com.fasterxml.jackson.databind.ser.std.StdSerializer;
import java.io.IOException;
import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;
import java.util.Locale;

/**
 * Writes a double property as a JSON number with a fixed count of decimals ({@code @Decimals(4) double x}
 * gives {@code 12.3400}), as KBH's JSON has always printed metres and seconds; a value that is not finite
 * (NaN, an infinity: a distance never measured) is written as {@code null}, never as {@code NaN}, which is
 * not JSON.
 */
@Retention(RetentionPolicy.RUNTIME)
@Target({ElementType.FIELD, ElementType.METHOD, ElementType.PARAMETER})
@JacksonAnnotationsInside
@JsonSerialize(using = Decimals.Writer.class)
public @interface Decimals {
    /** @return how many digits after the point */
    int value();

    /** The serializer behind the annotation; it reads the count of decimals from the property. */
    final class Writer extends StdSerializer<Double> implements ContextualSerializer {
        private final int places;

        /** Made by Jackson for {@link JsonSerialize}; {@link #createContextual} gives the property's own. */
        public Writer() {
            this(0);
        }

        private Writer(int places) {
            super(Double.class);
            this.places = places;
        }

        @Override
        public JsonSerializer<?> createContextual(SerializerProvider provider, BeanProperty property) {
            Decimals d = property == null ? null : property.getAnnotation(Decimals.class);
            return d == null ? this : new Writer(d.value());
        }

        @Override
        public void serialize(Double value, JsonGenerator gen, SerializerProvider provider) throws IOException {
            if (value == null || !Double.isFinite(value)) {
                gen.writeNull();
            } else {
                // Formatter's fixed form keeps the trailing zeros and the sign of -0.0, which BigDecimal drops.
                gen.writeNumber(String.format(Locale.ROOT, "%." + places + "f", value));
            }
        }
    }
}
