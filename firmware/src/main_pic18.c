/* main_pic18.c - PIC18F4550 robot base: clocks, configuration bits,
 * interrupts, main loop and the board.h implementation.
 *
 * Interrupts
 *   high priority: CCP1 / CCP2 compare (servo pulse edges) - nothing else, so
 *                  an edge is only ever delayed by the other channel, whose
 *                  events are half a frame away.
 *   low priority:  INT1 / INT2 (encoders), EUSART receive / transmit.
 * USB is polled from the main loop.
 *
 * Main loop: each pass takes at most MAIN_RX_BYTES_PER_PASS bytes from the
 * EUSART ring and at most USB_RX_BYTES_PER_POLL bytes of a bulk OUT packet,
 * then always runs the inter-byte timeouts, the command timeout (app_poll) and
 * the heartbeat, and clears the watchdog at its end: a pass is bounded whatever
 * arrives (bytes that find the ring full are counted, STATUS.rx_overflows), and
 * only a loop that gets round keeps the watchdog quiet. Time comes from Timer1
 * (board_now), not from counting passes. */
#include <stdint.h>
#include "pic18.h"
#include "fw_config.h"
#include "hmv_protocol.h"
#include "app.h"
#include "board.h"
#include "servo.h"
#include "encoder.h"
#include "uart_pic18.h"
#if FW_WITH_USB
#include "usb_pic18.h"
#endif

/* 20 MHz crystal / 5 = 4 MHz PLL input -> 96 MHz; CPU 96 / 2 = 48 MHz,
 * USB 96 / 2 = 48 MHz (full speed). */
#pragma config PLLDIV = 5
#pragma config CPUDIV = OSC1_PLL2
#pragma config USBDIV = 2
#pragma config FOSC = HSPLL_HS
#pragma config FCMEN = OFF
#pragma config IESO = OFF
#pragma config PWRT = ON
/* Brown-out reset at BORV = 1 (4.33 V typical, 4.11-4.55 V): at 48 MHz the
 * chip needs 4.2 V, so a sagging USB supply (servo inrush) resets it instead
 * of leaving it running out of specification. BORV = 0 (4.59 V typical, up to
 * 4.82 V) would trip within the USB supply's own range (4.75 V at a host port,
 * 4.40 V behind a bus-powered hub): docs/firmware.md. */
#pragma config BOR = ON
#pragma config BORV = 1
#pragma config VREGEN = ON
/* Watchdog always on: 4 ms nominal x 32 = 128 ms (min. ~ 100 ms over
 * temperature); cleared once at the end of every complete main-loop pass and
 * nowhere else. */
#pragma config WDT = ON
#pragma config WDTPS = 32
#pragma config CCP2MX = ON
#pragma config PBADEN = OFF
#pragma config LPT1OSC = OFF
#pragma config MCLRE = ON
#pragma config STVREN = ON
#pragma config LVP = OFF
#pragma config ICPRT = OFF
#pragma config XINST = OFF
#pragma config DEBUG = OFF
#pragma config CP0 = OFF
#pragma config CP1 = OFF
#pragma config CP2 = OFF
#pragma config CP3 = OFF
#pragma config CPB = OFF
#pragma config CPD = OFF
#pragma config WRT0 = OFF
#pragma config WRT1 = OFF
#pragma config WRT2 = OFF
#pragma config WRT3 = OFF
#pragma config WRTB = OFF
#pragma config WRTC = OFF
#pragma config WRTD = OFF
#pragma config EBTR0 = OFF
#pragma config EBTR1 = OFF
#pragma config EBTR2 = OFF
#pragma config EBTR3 = OFF
#pragma config EBTRB = OFF

/* Link ids given to app_link_init() / board_link_send(). */
#define LINK_UART 0u
#define LINK_USB  1u

static servo_chan_t servo_l;
static servo_chan_t servo_r;
static volatile uint32_t servo_frames;   /* left frames since reset (20 ms each) */
static volatile uint8_t servo_frame_seq; /* low byte of servo_frames, for readers */
static volatile uint8_t servo_right_seq; /* right frames since reset, mod 256 */
static volatile uint32_t clock_base;     /* board_now() at the left channel's last frame start */
static uint16_t ccp_next;                /* scratch of the high ISR */
static uint16_t boot_id;

/* Timer1 at the left channel's first frame start (1 ms after Timer1 starts). */
#define SERVO_FIRST_RISE 3000u

/* Bytes taken from the EUSART ring per main-loop pass (docs/firmware.md). */
#define MAIN_RX_BYTES_PER_PASS 4u

/* ---- interrupts ------------------------------------------------------------ */
void isr_high(void) __interrupt(1)
{
    if (PIR1bits.CCP1IF) {
        if (SERVO_NEXT_LEVEL(servo_l)) {
            PIN_SERVO_LEFT = 1;
        } else {
            PIN_SERVO_LEFT = 0;
        }
        PIR1bits.CCP1IF = 0;
        if (!servo_l.high) {
            servo_frames++;
            servo_frame_seq++;
            clock_base += SERVO_FRAME_TICKS;
        }
        SERVO_EVENT(servo_l, (uint16_t)(CCPR1L | ((uint16_t)CCPR1H << 8)), ccp_next);
        CCPR1H = (uint8_t)(ccp_next >> 8);
        CCPR1L = (uint8_t)ccp_next;
    }
    if (PIR2bits.CCP2IF) {
        if (SERVO_NEXT_LEVEL(servo_r)) {
            PIN_SERVO_RIGHT = 1;
        } else {
            PIN_SERVO_RIGHT = 0;
        }
        PIR2bits.CCP2IF = 0;
        if (!servo_r.high) { servo_right_seq++; }
        SERVO_EVENT(servo_r, (uint16_t)(CCPR2L | ((uint16_t)CCPR2H << 8)), ccp_next);
        CCPR2H = (uint8_t)(ccp_next >> 8);
        CCPR2L = (uint8_t)ccp_next;
    }
}

void isr_low(void) __interrupt(2)
{
    if (INTCON3bits.INT1IF) {
        INTCON3bits.INT1IF = 0;
        ENC_PULSE(enc_left);
    }
    if (INTCON3bits.INT2IF) {
        INTCON3bits.INT2IF = 0;
        ENC_PULSE(enc_right);
    }
    if (PIR1bits.RCIF) { UART_RX_ISR(); }
    if (PIE1bits.TXIE && PIR1bits.TXIF) { UART_TX_ISR(); }
}

/* ---- board.h ---------------------------------------------------------------- */
void board_servo_power(uint8_t on)
{
    servo_l.enabled = on;
    servo_r.enabled = on;
    if (on) {
        PIN_SERVO_POWER = 1;
    } else {
        PIN_SERVO_POWER = 0;
    }
}

void board_set_pulses_us(uint16_t left_us, uint16_t right_us)
{
    SERVO_CHAN_SET(servo_l, SERVO_US_TO_TICKS(left_us));
    SERVO_CHAN_SET(servo_r, SERVO_US_TO_TICKS(right_us));
}

/* Timer1 now, in two 8-bit reads (RD16 off), again if TMR1H moved between
 * them: a consistent value with no latch shared with the EUSART interrupt's
 * stamp. (With RD16 on, gpsim 0.31 returned TMR1H without latching it: now
 * and then a value 256 ticks ahead, a received byte seemingly 21.8 ms old,
 * and a frame dropped by the inter-byte timeout under a continuous flood.) */
static uint16_t tmr1(void)
{
    uint8_t hi;
    uint8_t lo;
    do {
        hi = TMR1H;
        lo = TMR1L;
    } while (hi != TMR1H);
    return (uint16_t)(lo | ((uint16_t)hi << 8));
}

/* A consistent view of the left channel's frame: re-read if a frame started
 * meanwhile (no need to mask the servo interrupt). */
static uint16_t now16;       /* Timer1 at the last snapshot */
static uint32_t snap_frames; /* servo_frames */
static uint32_t snap_base;   /* clock_base */
static uint16_t snap_since;  /* [tick] since the frame started */
static void frame_snapshot(void)
{
    uint8_t seq;
    uint16_t rise;
    do {
        seq = servo_frame_seq;
        snap_frames = servo_frames;
        snap_base = clock_base;
        rise = servo_l.rise;
        now16 = tmr1();
    } while (seq != servo_frame_seq);
    snap_since = (uint16_t)(now16 - rise);
}

static uint32_t clock(void)
{
    frame_snapshot();
    return snap_base + snap_since;
}

uint32_t board_now(void) { return clock(); }

uint32_t board_next_pulse(uint8_t wheel)
{
    uint8_t seq;
    uint32_t base;
    int16_t d;
    do {
        seq = servo_frame_seq;
        base = clock_base;
        d = (int16_t)(servo_r.rise - servo_l.rise); /* +-30000: right 10 ms after the left */
    } while (seq != servo_frame_seq);
    if (wheel == 0u) { return base + SERVO_FRAME_TICKS; }
    return base + (uint32_t)(int32_t)d + SERVO_FRAME_TICKS;
}

uint8_t board_pulse_epoch(void) { return (uint8_t)(servo_frame_seq + servo_right_seq); }

uint16_t board_rx_overflows(uint8_t link)
{
#if FW_WITH_UART
    uint16_t n;
    if (link == LINK_UART) {
        LOW_IRQ_OFF();
        n = uart_rx_overruns;
        LOW_IRQ_ON();
        return n;
    }
#endif
    (void)link;
    return 0; /* USB: the SIE answers NAK while the packet is not consumed */
}

uint16_t board_boot_id(void) { return boot_id; }

void board_read_encoders(hmv_encoders_t *out)
{
    /* Time since Timer1 started: frames begun since reset x 20 ms + ticks
     * since this frame started, less the 19 ms by which the first frame's
     * "previous" start (servo_timer_init) lies before Timer1's start (in
     * 32-bit microseconds: the timestamp wraps modulo 2^32 us). */
    frame_snapshot();
    out->timestamp_us = snap_frames * (uint32_t)SERVO_FRAME_US + snap_since / SERVO_TICKS_PER_US -
                        (uint32_t)((SERVO_FRAME_TICKS - SERVO_FIRST_RISE) / SERVO_TICKS_PER_US);

    LOW_IRQ_OFF();
    out->left = enc_left.count;
    out->right = enc_right.count;
    LOW_IRQ_ON();
}

void board_reset_encoders(void)
{
    LOW_IRQ_OFF();
    enc_reset(&enc_left);
    enc_reset(&enc_right);
    LOW_IRQ_ON();
}

void board_link_send(uint8_t link, const uint8_t HMV_NEAR *data, uint8_t len)
{
#if FW_WITH_USB
    if (link == LINK_USB) {
        usb_cdc_send(data, len);
        return;
    }
#endif
#if FW_WITH_UART
    if (link == LINK_UART) { uart_send(data, len); }
#endif
}

uint8_t board_usb_configured(void)
{
#if FW_WITH_USB
    return usb_configured();
#else
    return 0;
#endif
}

/* ---- set-up -------------------------------------------------------------------- */
static uint8_t reset_cause(void)
{
    uint8_t cause;
    if (!RCONbits.NOT_POR) {
        cause = HMV_RESET_POWER_ON;
    } else if (!RCONbits.NOT_TO) {
        cause = HMV_RESET_WATCHDOG;
    } else if (!RCONbits.NOT_BOR) {
        cause = HMV_RESET_BROWN_OUT;
    } else if (!RCONbits.NOT_RI || (STKPTR & 0xC0u)) {
        cause = HMV_RESET_OTHER;
    } else {
        cause = HMV_RESET_MCLR;
    }
    RCON |= 0x13u;   /* set NOT_POR, NOT_BOR, NOT_RI for the next reset */
    STKPTR &= 0x3Fu; /* clear STKFUL / STKUNF */
    return cause;
}

/* ---- boot identifier: a reset counter in data EEPROM (addresses 0, 1) ---- */
static uint8_t ee_read(uint8_t a)
{
    EEADR = a;
    EECON1 = 0x00; /* EEPGD = 0, CFGS = 0: data EEPROM */
    EECON1bits.RD = 1;
    return EEDATA;
}

static void ee_write(uint8_t a, uint8_t v)
{
    EEADR = a;
    EEDATA = v;
    EECON1 = 0x04; /* WREN, data EEPROM; interrupts are still off at boot */
    EECON2 = 0x55;
    EECON2 = 0xAA;
    EECON1bits.WR = 1;
    while (EECON1bits.WR) { CLRWDT(); /* about 4 ms per byte */ }
    EECON1bits.WREN = 0;
}

static uint16_t next_boot_id(void)
{
    uint16_t id = (uint16_t)(ee_read(0) | ((uint16_t)ee_read(1) << 8));
    id++;
    ee_write(0, (uint8_t)id);
    ee_write(1, (uint8_t)(id >> 8));
    return id;
}

static void ports_init(void)
{
    /* Wheels stopped at reset: servo power off, signals low. */
    LATD = 0;
    TRISD = 0xF0;  /* RD0..RD3 outputs */
    ADCON1 = 0x0F; /* all analog inputs off */
    CMCON = 0x07;  /* comparators off */
    TRISB |= 0x06; /* RB1, RB2 inputs */
}

static void servo_timer_init(void)
{
    uint16_t w = servo_us_to_ticks(SERVO_NEUTRAL_US);
    T1CON = 0x20; /* 8-bit reads (tmr1()), 1:4 prescaler, internal clock, off */
    TMR1H = 0;
    TMR1L = 0;
    servo_chan_init(&servo_l, SERVO_FIRST_RISE, w);
    /* board_now() = 0 when Timer1 starts: the left channel's "last" frame
     * start lies one frame before its first compare time. */
    clock_base = (uint32_t)SERVO_FIRST_RISE - SERVO_FRAME_TICKS;
    servo_chan_init(&servo_r, (uint16_t)(SERVO_FIRST_RISE + SERVO_RIGHT_PHASE_TICKS), w);
    T3CON = 0x00; /* CCP1 and CCP2 both use Timer1 */
    CCPR1H = (uint8_t)(SERVO_FIRST_RISE >> 8);
    CCPR1L = (uint8_t)(SERVO_FIRST_RISE & 0xFFu);
    CCPR2H = (uint8_t)((SERVO_FIRST_RISE + SERVO_RIGHT_PHASE_TICKS) >> 8);
    CCPR2L = (uint8_t)((SERVO_FIRST_RISE + SERVO_RIGHT_PHASE_TICKS) & 0xFFu);
    CCP1CON = 0x0A; /* compare, software interrupt on match */
    CCP2CON = 0x0A;
    PIR1bits.CCP1IF = 0;
    PIR2bits.CCP2IF = 0;
    IPR1bits.CCP1IP = 1;
    IPR2bits.CCP2IP = 1;
    PIE1bits.CCP1IE = 1;
    PIE2bits.CCP2IE = 1;
    T1CONbits.TMR1ON = 1;
}

static void encoder_irq_init(void)
{
    INTCON2bits.INTEDG1 = 1; /* rising edges */
    INTCON2bits.INTEDG2 = 1;
    INTCON3bits.INT1IP = 0; /* low priority */
    INTCON3bits.INT2IP = 0;
    INTCON3bits.INT1IF = 0;
    INTCON3bits.INT2IF = 0;
    INTCON3bits.INT1IE = 1;
    INTCON3bits.INT2IE = 1;
}

/* ---- transports ------------------------------------------------------------------ */
#if FW_WITH_UART
static app_link_t uart_link;
#endif
#if FW_WITH_USB
static app_link_t usb_link;
void usb_cdc_rx_byte(uint8_t b) { app_link_rx(&usb_link, b); }
#endif

#if FW_WITH_UART
/* Arrival of the newest byte in the ring, from the EUSART interrupt's Timer1
 * stamp: within the 21.8 ms Timer1 period of now, since a pass is shorter.
 * The stamp is read before the clock: a byte arriving in between then stamps
 * after the value used, never after now16 (read the other way round, its
 * stamp lay "ahead" of now16 and the byte seemed 21.8 ms old: a partial
 * frame dropped by the inter-byte timeout under a continuous flood). */
static uint32_t uart_rx_time(void)
{
    uint16_t stamp;
    uint32_t now;
    LOW_IRQ_OFF();
    stamp = uart_rx_stamp;
    LOW_IRQ_ON();
    now = clock();
    return now - (uint16_t)(now16 - stamp);
}
#endif

void main(void)
{
    uint8_t seen_seq;
    uint8_t frames;
    uint8_t led_div = 0;
    uint8_t b;
    uint8_t cause;
#if FW_WITH_UART
    uint8_t n;
    uint8_t done;
#endif

    cause = reset_cause();
    ports_init();
    boot_id = next_boot_id();
    app_init(cause, (uint8_t)((FW_WITH_USB ? HMV_TRANSPORT_USB_CDC : 0u) |
                              (FW_WITH_UART ? HMV_TRANSPORT_UART : 0u)));
    servo_timer_init();
    encoder_irq_init();
#if FW_WITH_UART
    app_link_init(&uart_link, LINK_UART);
    uart_init();
#endif
#if FW_WITH_USB
    app_link_init(&usb_link, LINK_USB);
    usb_init();
#endif
    RCONbits.IPEN = 1;
    INTCONbits.GIEH = 1;
    INTCONbits.GIEL = 1;

    seen_seq = servo_frame_seq;
    for (;;) {
#if FW_WITH_UART
        /* A bounded share of the received bytes; the rest waits in the ring. */
        n = 0;
        while (n < MAIN_RX_BYTES_PER_PASS && uart_rx_head != uart_rx_tail) {
            b = uart_rx_buf[uart_rx_tail & (UART_RX_SIZE - 1u)];
            uart_rx_tail++;
            n++;
            HMV_PARSER_TAKE(uart_link.parser, b, done); /* most bytes end here */
            if (!done) { app_link_rx(&uart_link, b); }
        }
        if (n != 0u) {
            /* Stamped once the ring is drained: while bytes wait, the pass
             * that drains it stamps the newest one (a flood skips the cost). */
            if (uart_rx_head == uart_rx_tail) { app_link_heard(&uart_link, uart_rx_time()); }
        } else if (uart_link.parser.count != 0u) {
            app_link_idle(&uart_link); /* a partial frame waits: the inter-byte timeout */
        }
#endif
#if FW_WITH_USB
        /* bounded: a few SIE events, USB_RX_BYTES_PER_POLL received bytes */
        if (usb_poll() != 0u || usb_rx_pending()) {
            app_link_heard(&usb_link, clock()); /* a packet arrives whole: its bytes are new */
        } else if (usb_link.parser.count != 0u) {
            app_link_idle(&usb_link);
        }
#endif
        app_poll();
        frames = (uint8_t)(servo_frame_seq - seen_seq);
        if (frames != 0u) {
            seen_seq = (uint8_t)(seen_seq + frames);
            led_div = (uint8_t)(led_div + frames);
            if (led_div >= 25u) {
                led_div = 0;
                __asm__("btg _LATD, 3, 0"); /* atomic: the servo ISR also writes LATD */
            }
        }
        CLRWDT(); /* a complete pass */
    }
}
