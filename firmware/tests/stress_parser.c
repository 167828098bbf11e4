/* stress_parser.c - long seeded random-stream test of the frame parser.
 *
 *   stress_parser [seed] [frames]
 *
 * Builds a byte stream of valid frames interleaved with noise, corrupted
 * frames (one bit flipped), truncated frames and frames of unknown type, cut
 * into segments separated by idle gaps (hmv_parser_flush). Checks
 *  1. the parser's output equals that of an independent reference decoder
 *     that scans each segment position by position from the written spec;
 *  2. every inserted valid frame is decoded, except where the reference shows
 *     that noise happened to form a CRC-valid frame overlapping it (counted);
 *  3. the parser's counters add up.
 * Meant to run under AddressSanitizer + UBSan. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "crc_ref.h"
#include "hmv_protocol.h"

static uint64_t rs;
static uint32_t rnd(void)
{
    rs ^= rs << 13;
    rs ^= rs >> 7;
    rs ^= rs << 17;
    return (uint32_t)(rs >> 11);
}

/* From docs/protocol.md, not from hmv_protocol.h: the types of protocol 2 and
 * the longest payload (STATUS, 24 bytes). */
static const uint8_t known[] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x80, 0x81, 0x82, 0x83, 0xFF};
#define REF_MAX_PAYLOAD 24

typedef struct {
    uint8_t type, seq, len;
    uint8_t payload[REF_MAX_PAYLOAD];
    size_t offset; /* where the inserted frame starts in the segment */
} ref_frame_t;

static int ref_known(uint8_t t)
{
    for (size_t i = 0; i < sizeof known; i++)
        if (known[i] == t) return 1;
    return 0;
}

/* Reference decoder: the spec applied to a whole segment. */
static size_t ref_decode(const uint8_t *s, size_t n, ref_frame_t *out, size_t max)
{
    size_t i = 0, k = 0;
    while (i < n) {
        if (s[i] != 0xA5 || i + 1 >= n || s[i + 1] > REF_MAX_PAYLOAD || i + 6 + s[i + 1] > n) {
            i++;
            continue;
        }
        uint8_t len = s[i + 1];
        uint16_t c = crc_ref(s + i + 1, (size_t)len + 3);
        if (s[i + 4 + len] != (uint8_t)(c >> 8) || s[i + 5 + len] != (uint8_t)c) {
            i++;
            continue;
        }
        if (ref_known(s[i + 2]) && k < max) {
            out[k].type = s[i + 2];
            out[k].seq = s[i + 3];
            out[k].len = len;
            memcpy(out[k].payload, s + i + 4, len);
            out[k].offset = i;
            k++;
        }
        i += (size_t)len + 6;
    }
    return k;
}

#define SEG_MAX 4096
#define FR_MAX  512

int main(int argc, char **argv)
{
    uint64_t seed = argc > 1 ? strtoull(argv[1], NULL, 0) : 20240601u;
    long frames_wanted = argc > 2 ? strtol(argv[2], NULL, 0) : 200000;
    rs = seed ? seed : 1;

    static uint8_t seg[SEG_MAX];
    static ref_frame_t inserted[FR_MAX], expect[FR_MAX];
    static hmv_frame_t got[FR_MAX];
    hmv_parser_t p;
    hmv_parser_init(&p);

    long frames_in = 0, found = 0, missed_collision = 0, mismatches = 0, noise_bytes = 0;
    long corrupted = 0, truncated = 0, unknown = 0, segments = 0, expected_total = 0;

    while (frames_in < frames_wanted) {
        size_t n = 0, ni = 0;
        int items = 1 + (int)(rnd() % 40);
        for (int it = 0; it < items && n + 64 < SEG_MAX && ni < FR_MAX; it++) {
            uint32_t kind = rnd() % 10;
            if (kind < 3) { /* noise, rich in start bytes and small lengths */
                int k = (int)(rnd() % 24);
                for (int j = 0; j < k; j++) {
                    uint32_t r = rnd() % 8;
                    seg[n++] = r == 0 ? 0xA5 : r == 1 ? (uint8_t)(rnd() % (REF_MAX_PAYLOAD + 4)) : (uint8_t)rnd();
                }
                noise_bytes += k;
                continue;
            }
            uint8_t pl[REF_MAX_PAYLOAD];
            uint8_t len = (uint8_t)(rnd() % (REF_MAX_PAYLOAD + 1));
            for (int j = 0; j < len; j++) pl[j] = (uint8_t)rnd();
            uint8_t type = known[rnd() % sizeof known];
            uint8_t seq = (uint8_t)rnd();
            uint8_t *f = seg + n;
            uint8_t fl = hmv_encode(f, 64, type, seq, pl, len);
            if (fl == 0) {
                CHECK(0);
                return 1;
            }
            if (kind < 7) { /* valid frame */
                ref_frame_t *r = &inserted[ni++];
                r->type = type;
                r->seq = seq;
                r->len = len;
                memcpy(r->payload, pl, len);
                r->offset = n;
                n += fl;
                frames_in++;
            } else if (kind == 7) { /* corrupted */
                f[rnd() % fl] ^= (uint8_t)(1u << (rnd() % 8));
                n += fl;
                corrupted++;
            } else if (kind == 8) { /* truncated */
                n += 1 + rnd() % (fl - 1);
                truncated++;
            } else { /* valid CRC, unknown type */
                uint8_t t;
                do t = (uint8_t)rnd();
                while (ref_known(t));
                n += hmv_encode(f, 64, t, seq, pl, len);
                unknown++;
            }
        }
        segments++;

        /* Parser under test: byte by byte, then the idle gap. */
        size_t ng = 0;
        hmv_frame_t fr;
        for (size_t i = 0; i < n; i++) {
            hmv_parser_push(&p, seg[i]);
            while (hmv_parser_next(&p, &fr)) {
                if (ng < FR_MAX) got[ng] = fr;
                ng++;
            }
            if (hmv_parser_pending(&p) > HMV_MAX_FRAME) {
                CHECK(0);
                return 1;
            }
        }
        while (hmv_parser_flush(&p, &fr)) {
            if (ng < FR_MAX) got[ng] = fr;
            ng++;
        }
        if (hmv_parser_pending(&p) != 0) {
            CHECK(0);
            return 1;
        }

        size_t ne = ref_decode(seg, n, expect, FR_MAX);
        expected_total += (long)ne;
        if (ne != ng) {
            mismatches++;
            if (mismatches < 5)
                fprintf(stderr, "segment %ld: parser %zu frames, reference %zu\n", segments, ng, ne);
        } else {
            for (size_t i = 0; i < ne; i++) {
                if (got[i].type != expect[i].type || got[i].seq != expect[i].seq ||
                    got[i].len != expect[i].len ||
                    memcmp(got[i].payload, expect[i].payload, expect[i].len) != 0) {
                    mismatches++;
                    break;
                }
            }
        }
        /* Every inserted frame must be among the decoded ones at its offset. */
        size_t e = 0;
        for (size_t i = 0; i < ni; i++) {
            while (e < ne && expect[e].offset < inserted[i].offset) e++;
            if (e < ne && expect[e].offset == inserted[i].offset && expect[e].seq == inserted[i].seq &&
                expect[e].type == inserted[i].type) {
                found++;
            } else {
                missed_collision++;
                if (getenv("STRESS_DEBUG")) {
                    for (size_t q = 0; q < ne; q++) {
                        size_t end = expect[q].offset + expect[q].len + 6;
                        if (expect[q].offset < inserted[i].offset + 6 && end > inserted[i].offset) {
                            fprintf(stderr,
                                    "miss at %zu (len %u): ref frame at %zu len %u:", inserted[i].offset,
                                    inserted[i].len, expect[q].offset, expect[q].len);
                            for (size_t z = expect[q].offset; z < end && z < n; z++)
                                fprintf(stderr, " %02X", seg[z]);
                            fprintf(stderr, "\n");
                        }
                    }
                }
            }
        }
    }

    CHECK_EQ(mismatches, 0);
    CHECK_EQ(p.stats.frames_ok, expected_total);
    /* A miss is only acceptable where the bytes before a real frame formed a
     * CRC-valid frame over its start (the reference decoder agrees, check 1).
     * Noise does so with probability ~1/65536 per candidate; a frame that
     * lost only its last byte does so with 1/256 when the next frame's start
     * byte 0xA5 stands in for its CRC low byte. Either way rare: */
    CHECK(missed_collision <= frames_in / 5000 + 5);
    CHECK_EQ(found + missed_collision, frames_in);
    CHECK(p.stats.crc_errors >= (hmv_counter_t)corrupted / 2);
    CHECK(p.stats.unknown_type + (hmv_counter_t)missed_collision >= (hmv_counter_t)unknown);
    CHECK_EQ(p.stats.overflows, 0);
    printf(
        "seed %llu: %ld segments, %ld valid frames inserted, %ld decoded, %ld lost to CRC-valid overlaps\n",
        (unsigned long long)seed, segments, frames_in, found, missed_collision);
    printf("  noise bytes %ld, corrupted %ld, truncated %ld, unknown-type %ld\n", noise_bytes, corrupted,
           truncated, unknown);
    printf("  parser: ok %lu, skipped %lu, crc %lu, length %lu, truncated %lu, unknown %lu\n",
           (unsigned long)p.stats.frames_ok, (unsigned long)p.stats.bytes_skipped,
           (unsigned long)p.stats.crc_errors, (unsigned long)p.stats.length_errors,
           (unsigned long)p.stats.truncated, (unsigned long)p.stats.unknown_type);
    return check_summary("stress_parser");
}
