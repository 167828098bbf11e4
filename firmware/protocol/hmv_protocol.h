/*
 * hmv_protocol.h - harmonav host <-> robot base wire protocol.
 *
 * The one source of truth for the byte protocol between the navigation host
 * and the PIC18F4550 robot base. Portable C99, used unchanged by the firmware
 * (SDCC pic16: no malloc, no 64-bit arithmetic, 8-bit sizes) and by host code
 * (gcc / g++; safe to include from C++, every symbol is extern "C").
 *
 * Frame (all sizes in bytes):
 *
 *   +------+-----+------+-----+-------------+--------+--------+
 *   | SOF  | LEN | TYPE | SEQ | PAYLOAD     | CRC_HI | CRC_LO |
 *   | 0xA5 |  1  |  1   |  1  | LEN (0..24) |   1    |   1    |
 *   +------+-----+------+-----+-------------+--------+--------+
 *
 *   CRC = CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final
 *   xor) over LEN, TYPE, SEQ and PAYLOAD, sent most significant byte first.
 *   Multi-byte payload fields are little-endian. See docs/protocol.md.
 */
#ifndef HMV_PROTOCOL_H
#define HMV_PROTOCOL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Pointer arguments of every function here point into RAM: data-space
 * pointers on the PIC (SDCC's generic pointers cost a library call per
 * access; the firmware's frames, replies and parser state are all in RAM),
 * plain pointers elsewhere. */
#if defined(__SDCC_pic16)
#define HMV_NEAR __data
#else
#define HMV_NEAR
#endif

/* ---- framing constants ------------------------------------------------- */
#define HMV_PROTOCOL_VERSION        2u
#define HMV_SOF                     0xA5u
#define HMV_HEADER_SIZE             4u /* SOF, LEN, TYPE, SEQ */
#define HMV_CRC_SIZE                2u
#define HMV_MAX_PAYLOAD             24u
#define HMV_MIN_FRAME               (HMV_HEADER_SIZE + HMV_CRC_SIZE)                   /* 6 */
#define HMV_MAX_FRAME               (HMV_HEADER_SIZE + HMV_MAX_PAYLOAD + HMV_CRC_SIZE) /* 30 */
#define HMV_FRAME_SIZE(payload_len) ((uint8_t)(HMV_MIN_FRAME + (payload_len)))

/* Inter-byte timeout: a frame's bytes must follow each other with no gap of
 * this long; the receiver discards a partial frame after such a gap
 * (hmv_parser_flush). Measured in time, independent of the 20 ms servo frame;
 * the base's value is set with SET_INTERBYTE. At 115200 baud a byte takes
 * 87 us, so the default leaves a writer 5 ms between two writes of a frame. */
#define HMV_INTERBYTE_TIMEOUT_MS HMV_INTERBYTE_DEFAULT_MS
#define HMV_INTERBYTE_DEFAULT_MS 5u
#define HMV_INTERBYTE_MIN_MS     1u
#define HMV_INTERBYTE_MAX_MS     1000u

/* A request repeating the previous request's SEQ, TYPE and payload on the same
 * link within this time is a retry: the base answers it with its last reply
 * again and does not execute it twice. Hosts give distinct requests distinct
 * SEQ numbers. */
#define HMV_RETRY_WINDOW_MS 1000u

/* ---- message types ------------------------------------------------------
 * Requests (host -> base) are 0x01..0x7F, replies (base -> host) 0x80..0xFF.
 * Every request gets exactly one reply carrying the request's SEQ. */
#define HMV_MSG_PING           0x01u /* -> VERSION                          */
#define HMV_MSG_SET_SPEED      0x02u /* i16 left, i16 right -> ACK          */
#define HMV_MSG_GET_ENCODERS   0x03u /* -> ENCODERS                         */
#define HMV_MSG_STOP           0x04u /* -> ACK                              */
#define HMV_MSG_SERVO_POWER    0x05u /* u8 on (0/1) -> ACK                  */
#define HMV_MSG_SET_TIMEOUT    0x06u /* u16 timeout [ms] -> ACK             */
#define HMV_MSG_GET_STATUS     0x07u /* -> STATUS                           */
#define HMV_MSG_RESET_ENCODERS 0x08u /* -> ACK                              */
#define HMV_MSG_SET_INTERBYTE  0x09u /* u16 inter-byte timeout [ms] -> ACK  */

#define HMV_MSG_ACK      0x80u /* u8 acknowledged request type             */
#define HMV_MSG_VERSION  0x81u /* hmv_version_t                            */
#define HMV_MSG_ENCODERS 0x82u /* hmv_encoders_t                           */
#define HMV_MSG_STATUS   0x83u /* hmv_status_t                             */
#define HMV_MSG_ERROR    0xFFu /* u8 error code, u8 offending request type */

/* Payload lengths of each message type. */
#define HMV_LEN_PING           0u
#define HMV_LEN_SET_SPEED      4u
#define HMV_LEN_GET_ENCODERS   0u
#define HMV_LEN_STOP           0u
#define HMV_LEN_SERVO_POWER    1u
#define HMV_LEN_SET_TIMEOUT    2u
#define HMV_LEN_GET_STATUS     0u
#define HMV_LEN_RESET_ENCODERS 0u
#define HMV_LEN_SET_INTERBYTE  2u
#define HMV_LEN_ACK            1u
#define HMV_LEN_VERSION        6u
#define HMV_LEN_ENCODERS       14u
#define HMV_LEN_STATUS         24u
#define HMV_LEN_ERROR          2u

/* ---- error codes (payload byte 0 of HMV_MSG_ERROR) ---------------------- */
#define HMV_ERR_NONE        0x00u /* (never sent) success                       */
#define HMV_ERR_BAD_LENGTH  0x01u /* payload length wrong for the request type  */
#define HMV_ERR_RANGE       0x02u /* a field is out of its documented range     */
#define HMV_ERR_NOT_REQUEST 0x03u /* a reply type (>= 0x80) was sent to the base */
#define HMV_ERR_POWER_OFF   0x04u /* non-zero speed while servo power is off    */

/* ---- value ranges -------------------------------------------------------- */
/* Wheel speed command: pulse-width offset [us] from the 1500 us neutral pulse,
 * positive = that wheel drives the robot forward. */
#define HMV_SPEED_MIN          (-500)
#define HMV_SPEED_MAX          500
#define HMV_TIMEOUT_MIN_MS     20u
#define HMV_TIMEOUT_MAX_MS     60000u
#define HMV_TIMEOUT_DEFAULT_MS 500u

/* VERSION.transports bits */
#define HMV_TRANSPORT_USB_CDC 0x01u
#define HMV_TRANSPORT_UART    0x02u

/* STATUS.flags bits */
#define HMV_STATUS_SERVO_POWER    0x01u /* servo supply switched on              */
#define HMV_STATUS_TIMED_OUT      0x02u /* wheels stopped by the command timeout  */
#define HMV_STATUS_ERROR_STOP     0x04u /* wheels stopped by an error             */
#define HMV_STATUS_USB_CONFIGURED 0x08u
/* STATUS.reset_cause values */
#define HMV_RESET_POWER_ON  0x00u
#define HMV_RESET_WATCHDOG  0x01u
#define HMV_RESET_BROWN_OUT 0x02u
#define HMV_RESET_MCLR      0x03u
#define HMV_RESET_OTHER     0x04u /* RESET instruction, stack fault, ...      */

/* ---- decoded frame and payload structures ------------------------------- */
typedef struct {
    uint8_t type;
    uint8_t seq;
    uint8_t len; /* payload length, 0..HMV_MAX_PAYLOAD */
    uint8_t payload[HMV_MAX_PAYLOAD];
} hmv_frame_t;

typedef struct {
    int16_t left;  /* [us offset], HMV_SPEED_MIN..HMV_SPEED_MAX */
    int16_t right; /* [us offset] */
} hmv_speed_t;

/* boot_id: changes at every reset of the base (a reset counter kept in the
 * PIC's data EEPROM; the bench draws one at start). A host that sees it change
 * knows the base reset: its counters restarted and its settings are the
 * defaults again. */
typedef struct {
    int32_t left;          /* [encoder pulses], signed by commanded direction */
    int32_t right;         /* [encoder pulses] */
    uint32_t timestamp_us; /* [us] since reset, wraps modulo 2^32            */
    uint16_t boot_id;
} hmv_encoders_t;

typedef struct {
    uint8_t protocol; /* HMV_PROTOCOL_VERSION of the firmware */
    uint8_t fw_major;
    uint8_t fw_minor;
    uint8_t transports; /* HMV_TRANSPORT_* bits built in */
    uint16_t boot_id;
} hmv_version_t;

typedef struct {
    uint8_t flags;           /* HMV_STATUS_* bits */
    uint8_t reset_cause;     /* HMV_RESET_*       */
    uint16_t timeout_ms;     /* [ms] current command timeout */
    int16_t speed_left;      /* [us offset] speed in force now */
    int16_t speed_right;     /* [us offset] */
    uint16_t frames_ok;      /* valid frames received on this link (mod 2^16) */
    uint16_t frames_bad;     /* CRC, length and truncation errors (mod 2^16)   */
    uint16_t frames_unknown; /* CRC-valid frames of unknown type (mod 2^16) */
    uint16_t timeouts;       /* times the command timeout stopped the wheels  */
    uint16_t boot_id;
    uint16_t rx_overflows;   /* received bytes lost: receive ring or EUSART overrun (mod 2^16) */
    uint16_t interbyte_ms;   /* [ms] inter-byte timeout in force */
    uint16_t retries;        /* retried requests answered from the last reply (mod 2^16) */
} hmv_status_t;

typedef struct {
    uint8_t code;         /* HMV_ERR_* */
    uint8_t request_type; /* type of the request that failed */
} hmv_error_t;

/* ---- CRC ------------------------------------------------------------------ */
#define HMV_CRC_INIT 0xFFFFu
/* Update a CRC-16/CCITT-FALSE with one byte. */
uint16_t hmv_crc16_update(uint16_t crc, uint8_t byte);
/* CRC-16/CCITT-FALSE of len bytes (init 0xFFFF). */
uint16_t hmv_crc16(const uint8_t HMV_NEAR *data, uint8_t len);

/* ---- encoding --------------------------------------------------------------
 * Every encoder writes one complete frame into buf (capacity cap bytes) and
 * returns its length, or 0 if cap is too small or an argument is invalid
 * (payload longer than HMV_MAX_PAYLOAD, payload NULL with len > 0). */
uint8_t hmv_encode(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t type, uint8_t seq, const uint8_t HMV_NEAR *payload, uint8_t len);

uint8_t hmv_encode_ping(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq);
uint8_t hmv_encode_set_speed(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, int16_t left, int16_t right);
uint8_t hmv_encode_get_encoders(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq);
uint8_t hmv_encode_stop(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq);
uint8_t hmv_encode_servo_power(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint8_t on);
uint8_t hmv_encode_set_timeout(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint16_t timeout_ms);
uint8_t hmv_encode_get_status(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq);
uint8_t hmv_encode_reset_encoders(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq);
uint8_t hmv_encode_set_interbyte(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint16_t interbyte_ms);

uint8_t hmv_encode_ack(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint8_t acked_type);
uint8_t hmv_encode_version(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, const hmv_version_t HMV_NEAR *v);
uint8_t hmv_encode_encoders(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, const hmv_encoders_t HMV_NEAR *e);
uint8_t hmv_encode_status(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, const hmv_status_t HMV_NEAR *s);
uint8_t hmv_encode_error(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint8_t code, uint8_t request_type);

/* ---- payload decoding ------------------------------------------------------
 * Each returns HMV_ERR_NONE and fills *out, or HMV_ERR_BAD_LENGTH if the
 * frame's type or payload length does not match. Range checks are left to the
 * caller (the firmware answers HMV_ERR_RANGE). */
uint8_t hmv_decode_set_speed(const hmv_frame_t HMV_NEAR *f, hmv_speed_t HMV_NEAR *out);
uint8_t hmv_decode_servo_power(const hmv_frame_t HMV_NEAR *f, uint8_t HMV_NEAR *on);
uint8_t hmv_decode_set_timeout(const hmv_frame_t HMV_NEAR *f, uint16_t HMV_NEAR *timeout_ms);
uint8_t hmv_decode_set_interbyte(const hmv_frame_t HMV_NEAR *f, uint16_t HMV_NEAR *interbyte_ms);
uint8_t hmv_decode_ack(const hmv_frame_t HMV_NEAR *f, uint8_t HMV_NEAR *acked_type);
uint8_t hmv_decode_version(const hmv_frame_t HMV_NEAR *f, hmv_version_t HMV_NEAR *out);
uint8_t hmv_decode_encoders(const hmv_frame_t HMV_NEAR *f, hmv_encoders_t HMV_NEAR *out);
uint8_t hmv_decode_status(const hmv_frame_t HMV_NEAR *f, hmv_status_t HMV_NEAR *out);
uint8_t hmv_decode_error(const hmv_frame_t HMV_NEAR *f, hmv_error_t HMV_NEAR *out);

/* 1 if type is a defined message type (request or reply), else 0. */
uint8_t hmv_type_known(uint8_t type);
/* Payload length defined for a known type; 0xFF for an unknown type. */
uint8_t hmv_type_payload_len(uint8_t type);
/* The reply type a request is answered with when it succeeds (VERSION,
 * ENCODERS, STATUS or ACK); 0xFF for a type that is not a request. */
uint8_t hmv_reply_type(uint8_t request_type);

/* ---- incremental parser ----------------------------------------------------
 * Byte-at-a-time, no dynamic memory, bounded buffer. A candidate frame that
 * fails its length or CRC check is dropped by one byte only and the bytes after
 * its start byte are scanned again, so a valid frame that follows (or hides
 * inside) noise is always found. Use:
 *
 *     hmv_parser_push(&p, byte);
 *     while (hmv_parser_next(&p, &frame)) handle(&frame);
 *
 * and, after the inter-byte timeout of silence on the link,
 *
 *     while (hmv_parser_flush(&p, &frame)) handle(&frame);
 *
 * Cost per byte (the firmware's receive path): a byte outside any frame or
 * inside an incomplete candidate is stored or counted and nothing else; the
 * CRC is computed once per complete candidate (HMV_PARSER_DUE tells when
 * next() can find something, so a caller may skip the call). */
#ifndef HMV_COUNTER_T
#ifdef __SDCC
#define HMV_COUNTER_T uint16_t
#else
#define HMV_COUNTER_T uint32_t
#endif
#endif
typedef HMV_COUNTER_T hmv_counter_t;

typedef struct {
    hmv_counter_t frames_ok;     /* frames delivered                              */
    hmv_counter_t bytes_skipped; /* bytes outside any frame (noise, lost sync)    */
    hmv_counter_t crc_errors;    /* candidate frames with a wrong CRC (dropped)   */
    hmv_counter_t length_errors; /* candidate frames with LEN > HMV_MAX_PAYLOAD   */
    hmv_counter_t truncated;     /* partial frames discarded by hmv_parser_flush  */
    hmv_counter_t unknown_type;  /* CRC-valid frames of an unknown type (dropped) */
    hmv_counter_t overflows;     /* bytes lost because next() was not called      */
} hmv_parser_stats_t;

/* The parser's buffer: twice a frame, so that the unconsumed bytes (at most a
 * frame) are moved to its front about once per frame's worth of bytes, not
 * after every dropped candidate. */
#define HMV_PARSER_BUF (2u * HMV_MAX_FRAME)

typedef struct {
    uint8_t buf[HMV_PARSER_BUF];
    uint8_t start; /* index of the first unconsumed byte in buf */
    uint8_t count; /* number of unconsumed bytes                */
    uint8_t need;  /* next() can make progress once count >= need */
    uint8_t drops; /* candidates dropped (CRC, length, truncated, unknown), mod 256 */
    hmv_parser_stats_t stats;
} hmv_parser_t;

void hmv_parser_init(hmv_parser_t HMV_NEAR *p);
/* Append one received byte. Returns 1, or 0 if the buffer was full and the
 * oldest byte had to be discarded (stats.overflows; never happens when next()
 * is called until it returns 0 after every push). */
uint8_t hmv_parser_push(hmv_parser_t HMV_NEAR *p, uint8_t byte);
/* 1 when next() may return a frame or drop a candidate; 0 when it would
 * return 0 without changing anything (calling it anyway is always correct). */
#define HMV_PARSER_DUE(p) ((p)->count >= (p)->need)
/* The two commonest cases of push() + next(), as a statement on a parser
 * lvalue P (a global on the PIC: direct addressing, no call): a byte between
 * frames that cannot start one is counted as skipped, a byte inside a
 * candidate still short of `need` is stored. `done` becomes 1 then; 0 means
 * the caller does the full push() (and next() when due) itself. Both cases
 * leave next() with nothing to do. */
#define HMV_PARSER_TAKE(P, b, done)                                                                         \
    do {                                                                                                     \
        (done) = 0;                                                                                          \
        if ((P).count == 0u) {                                                                               \
            if ((b) != HMV_SOF) {                                                                            \
                (P).stats.bytes_skipped++;                                                                   \
                (done) = 1;                                                                                  \
            }                                                                                                \
        } else if ((uint8_t)((P).count + 1u) < (P).need && (uint8_t)((P).start + (P).count) < HMV_PARSER_BUF) { \
            (P).buf[(uint8_t)((P).start + (P).count)] = (b);                                                 \
            (P).count++;                                                                                     \
            (done) = 1;                                                                                      \
        }                                                                                                    \
    } while (0)
/* Extract the next complete valid frame into *out: returns 1 if one was
 * written, 0 if more bytes are needed. */
uint8_t hmv_parser_next(hmv_parser_t HMV_NEAR *p, hmv_frame_t HMV_NEAR *out);
/* The link has been idle: like next(), but an incomplete candidate frame is
 * discarded (stats.truncated) instead of waited for. Call until it returns 0;
 * afterwards the parser holds no bytes. */
uint8_t hmv_parser_flush(hmv_parser_t HMV_NEAR *p, hmv_frame_t HMV_NEAR *out);
/* Number of bytes currently buffered (0 when between frames). */
uint8_t hmv_parser_pending(const hmv_parser_t HMV_NEAR *p);
/* Total of the frame-level error counters (crc + length + truncated). */
hmv_counter_t hmv_parser_errors(const hmv_parser_t HMV_NEAR *p);

/* ---- little-endian helpers (also handy for host code) ---------------------- */
void hmv_put_u16(uint8_t HMV_NEAR *p, uint16_t v);
void hmv_put_u32(uint8_t HMV_NEAR *p, uint32_t v);
uint16_t hmv_get_u16(const uint8_t HMV_NEAR *p);
uint32_t hmv_get_u32(const uint8_t HMV_NEAR *p);

#ifdef __cplusplus
}
#endif

#endif /* HMV_PROTOCOL_H */
