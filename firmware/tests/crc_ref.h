/* crc_ref.h - bit-serial CRC-16/CCITT-FALSE straight from its definition
 * (MSB first, poly 0x1021, init 0xFFFF), independent of hmv_crc16(). */
#ifndef HMV_CRC_REF_H
#define HMV_CRC_REF_H
#include <stddef.h>
#include <stdint.h>
static inline uint16_t crc_ref(const uint8_t *d, size_t n)
{
    uint16_t crc = 0xFFFF;
    for (size_t i = 0; i < n; i++) {
        for (int b = 7; b >= 0; b--) {
            int in = (d[i] >> b) & 1;
            int top = (crc >> 15) & 1;
            crc = (uint16_t)(crc << 1);
            if (in ^ top) crc ^= 0x1021;
        }
    }
    return crc;
}
/* Build a frame by hand from its definition. */
static inline size_t frame_ref(uint8_t *out, uint8_t type, uint8_t seq, const uint8_t *pl, uint8_t len)
{
    out[0] = 0xA5;
    out[1] = len;
    out[2] = type;
    out[3] = seq;
    for (uint8_t i = 0; i < len; i++) out[4 + i] = pl[i];
    uint16_t c = crc_ref(out + 1, (size_t)len + 3);
    out[4 + len] = (uint8_t)(c >> 8);
    out[5 + len] = (uint8_t)c;
    return (size_t)len + 6;
}
#endif
