/* test_doc_examples.c - the hex examples in docs/protocol.md must be what the
 * encoder produces, and their CRCs must match the bit-serial definition.
 *
 *   test_doc_examples docs/protocol.md          check the document
 *   test_doc_examples docs/protocol.md --print  print the example block as it
 *                                               should read (to update the doc)
 *
 * Example lines live in the fenced block opened by "```frames" and look like
 *   set_speed seq=2 left=200 right=-200 -> A5 04 02 02 C8 00 38 FF 1B 5E
 *   crc 31 32 33 34 35 36 37 38 39 -> 29B1 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "crc_ref.h"
#include "hmv_protocol.h"

static long arg(const char *line, const char *key, long dflt)
{
    char pat[32];
    snprintf(pat, sizeof pat, " %s=", key);
    const char *p = strstr(line, pat);
    return p ? strtol(p + strlen(pat), NULL, 0) : dflt;
}

/* Encode the message named on the line; returns the length or 0. */
static uint8_t encode_line(const char *line, uint8_t *b)
{
    char name[32] = {0};
    sscanf(line, "%31s", name);
    uint8_t cap = HMV_MAX_FRAME;
    uint8_t seq = (uint8_t)arg(line, "seq", 0);
    if (!strcmp(name, "ping")) return hmv_encode_ping(b, cap, seq);
    if (!strcmp(name, "set_speed"))
        return hmv_encode_set_speed(b, cap, seq, (int16_t)arg(line, "left", 0),
                                    (int16_t)arg(line, "right", 0));
    if (!strcmp(name, "get_encoders")) return hmv_encode_get_encoders(b, cap, seq);
    if (!strcmp(name, "stop")) return hmv_encode_stop(b, cap, seq);
    if (!strcmp(name, "servo_power")) return hmv_encode_servo_power(b, cap, seq, (uint8_t)arg(line, "on", 0));
    if (!strcmp(name, "set_timeout"))
        return hmv_encode_set_timeout(b, cap, seq, (uint16_t)arg(line, "ms", 0));
    if (!strcmp(name, "get_status")) return hmv_encode_get_status(b, cap, seq);
    if (!strcmp(name, "reset_encoders")) return hmv_encode_reset_encoders(b, cap, seq);
    if (!strcmp(name, "set_interbyte"))
        return hmv_encode_set_interbyte(b, cap, seq, (uint16_t)arg(line, "ms", 0));
    if (!strcmp(name, "ack")) return hmv_encode_ack(b, cap, seq, (uint8_t)arg(line, "type", 0));
    if (!strcmp(name, "version")) {
        hmv_version_t v = {(uint8_t)arg(line, "protocol", 0), (uint8_t)arg(line, "major", 0),
                           (uint8_t)arg(line, "minor", 0), (uint8_t)arg(line, "transports", 0),
                           (uint16_t)arg(line, "boot", 0)};
        return hmv_encode_version(b, cap, seq, &v);
    }
    if (!strcmp(name, "encoders")) {
        hmv_encoders_t e = {(int32_t)arg(line, "left", 0), (int32_t)arg(line, "right", 0),
                            (uint32_t)arg(line, "t_us", 0), (uint16_t)arg(line, "boot", 0)};
        return hmv_encode_encoders(b, cap, seq, &e);
    }
    if (!strcmp(name, "status")) {
        hmv_status_t s = {(uint8_t)arg(line, "flags", 0),       (uint8_t)arg(line, "reset", 0),
                          (uint16_t)arg(line, "timeout_ms", 0), (int16_t)arg(line, "left", 0),
                          (int16_t)arg(line, "right", 0),       (uint16_t)arg(line, "ok", 0),
                          (uint16_t)arg(line, "bad", 0),        (uint16_t)arg(line, "unknown", 0),
                          (uint16_t)arg(line, "timeouts", 0),   (uint16_t)arg(line, "boot", 0),
                          (uint16_t)arg(line, "lost", 0),       (uint16_t)arg(line, "interbyte_ms", 0),
                          (uint16_t)arg(line, "retries", 0)};
        return hmv_encode_status(b, cap, seq, &s);
    }
    if (!strcmp(name, "error"))
        return hmv_encode_error(b, cap, seq, (uint8_t)arg(line, "code", 0), (uint8_t)arg(line, "type", 0));
    return 0;
}

static size_t parse_hex(const char *s, uint8_t *out, size_t max)
{
    size_t n = 0;
    unsigned v;
    int used;
    while (n < max && sscanf(s, " %2x%n", &v, &used) == 1) {
        out[n++] = (uint8_t)v;
        s += used;
    }
    return n;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s docs/protocol.md [--print]\n", argv[0]);
        return 2;
    }
    int print = argc > 2 && !strcmp(argv[2], "--print");
    FILE *f = fopen(argv[1], "r");
    if (!f) {
        perror(argv[1]);
        return 2;
    }
    char line[512];
    int in_block = 0, examples = 0, crcs = 0;
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\r\n")] = 0;
        if (!strncmp(line, "```frames", 9)) {
            in_block = 1;
            if (print) puts(line);
            continue;
        }
        if (in_block && !strncmp(line, "```", 3)) {
            in_block = 0;
            if (print) puts(line);
            continue;
        }
        if (!in_block) continue;
        char *arrow = strstr(line, "->");
        if (!arrow) {
            if (print) puts(line);
            continue;
        }
        uint8_t doc[64], enc[HMV_MAX_FRAME];
        if (!strncmp(line, "crc ", 4)) {
            uint8_t data[64];
            *arrow = 0;
            size_t n = parse_hex(line + 4, data, sizeof data);
            unsigned want = (unsigned)strtoul(arrow + 2, NULL, 16);
            uint16_t c = hmv_crc16(data, (uint8_t)n);
            CHECK_EQ(c, crc_ref(data, n));
            if (print) {
                printf("%s-> %04X\n", line, c);
            } else {
                CHECK_EQ(c, want);
                if (c != want) fprintf(stderr, "  doc line: %s\n", line);
            }
            crcs++;
            continue;
        }
        size_t nd = parse_hex(arrow + 2, doc, sizeof doc);
        *arrow = 0;
        uint8_t ne = encode_line(line, enc);
        CHECK(ne > 0);
        if (ne == 0) {
            fprintf(stderr, "  unknown example: %s\n", line);
            continue;
        }
        /* The frame's CRC from the bit-serial definition. */
        uint16_t c = crc_ref(enc + 1, (size_t)ne - 3);
        CHECK_EQ(enc[ne - 2], c >> 8);
        CHECK_EQ(enc[ne - 1], c & 0xFF);
        if (print) {
            printf("%s->", line);
            for (uint8_t i = 0; i < ne; i++) printf(" %02X", enc[i]);
            printf("\n");
        } else {
            int same = nd == ne && memcmp(doc, enc, ne) == 0;
            CHECK(same);
            if (!same) {
                fprintf(stderr, "  doc line: %s\n  encoder:  ", line);
                for (uint8_t i = 0; i < ne; i++) fprintf(stderr, " %02X", enc[i]);
                fprintf(stderr, "\n");
            }
        }
        examples++;
    }
    fclose(f);
    if (print) return 0;
    CHECK(examples >= 13); /* every message type has an example */
    CHECK(crcs >= 2);
    printf("%d frame examples, %d CRC examples checked\n", examples, crcs);
    return check_summary("test_doc_examples");
}
