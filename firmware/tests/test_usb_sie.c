/* test_usb_sie.c - the PIC18F4550 USB hardware layer (src/usb_pic18.c) with
 * usb_ctrl.c on the host, against a model of the SIE's side of the buffer
 * descriptors: the test plays the host and the SIE, the firmware code runs
 * unchanged on a host stand-in of the SFRs (gen_device.py --host).
 *
 * Covered: bus reset, SETUP with PKTDIS, EP0 data stages and toggles, STALL,
 * SET_ADDRESS reaching UADDR, SET_CONFIGURATION enabling EP1/EP2, bulk OUT
 * data to the application and bulk IN replies with DATA0/DATA1 toggling,
 * halt and clear of a bulk endpoint. */
#include <stdint.h>
#include <string.h>
#include "check.h"
#include "pic18f4550.h"
#include "usb_ctrl.h"
#include "usb_desc.h"
#include "usb_pic18.h"

volatile uint8_t hmv_sfr[256];

typedef struct {
    uint8_t stat, cnt, adrl, adrh;
} bd_t;
extern volatile bd_t usb_bdt[6];
extern volatile uint8_t ep0_out_buf[8], ep0_in_buf[8], ep2_out_buf[64], ep2_in_buf[64];

#define UOWN   0x80
#define DTS    0x40
#define BSTALL 0x04

/* application side */
static uint8_t app_rx[256];
static int app_rx_n;
static int app_stops;
void usb_cdc_rx_byte(uint8_t b)
{
    if (app_rx_n < (int)sizeof app_rx) app_rx[app_rx_n++] = b;
}
void app_stop(uint8_t reason)
{
    (void)reason;
    app_stops++;
}

/* SIE model: buffer by BD address */
static volatile uint8_t *buf_at(uint16_t a)
{
    if (a == 0x420) return ep0_out_buf;
    if (a == 0x428) return ep0_in_buf;
    if (a == 0x440) return ep2_out_buf;
    if (a == 0x480) return ep2_in_buf;
    return NULL;
}
static uint16_t bd_addr(int i) { return (uint16_t)(usb_bdt[i].adrl | (usb_bdt[i].adrh << 8)); }

static void transaction_done(uint8_t ep, int in)
{
    USTAT = (uint8_t)((ep << 3) | (in ? 0x04 : 0));
    UIRbits.TRNIF = 1;
    usb_poll();
    CHECK_EQ(UIRbits.TRNIF, 0); /* the firmware took it */
}

static void bus_reset(void)
{
    UIRbits.URSTIF = 1;
    usb_poll();
}

/* Host sends SETUP: the SIE needs EP0 OUT armed. */
static void sie_setup(uint8_t bm, uint8_t req, uint16_t v, uint16_t i, uint16_t len)
{
    CHECK(usb_bdt[0].stat & UOWN);
    uint8_t p[8] = {bm,           req,
                    (uint8_t)v,   (uint8_t)(v >> 8),
                    (uint8_t)i,   (uint8_t)(i >> 8),
                    (uint8_t)len, (uint8_t)(len >> 8)};
    volatile uint8_t *b = buf_at(bd_addr(0));
    CHECK(b != NULL);
    if (!b) return;
    for (int k = 0; k < 8; k++) b[k] = p[k];
    usb_bdt[0].cnt = 8;
    usb_bdt[0].stat = 0x0D << 2; /* PID SETUP, UOWN cleared by the SIE */
    UCONbits.PKTDIS = 1;
    transaction_done(0, 0);
    CHECK_EQ(UCONbits.PKTDIS, 0);
}

/* Host IN token on endpoint ep (BD index bd): returns length, -1 NAK, -2 STALL. */
static int sie_in(int ep, int bd, uint8_t *out, int *data1)
{
    uint8_t st = usb_bdt[bd].stat;
    if (!(st & UOWN)) return -1;
    if (st & BSTALL) return -2;
    int n = usb_bdt[bd].cnt;
    volatile uint8_t *b = buf_at(bd_addr(bd));
    CHECK(b != NULL);
    for (int k = 0; k < n && b; k++) out[k] = b[k];
    *data1 = (st & DTS) != 0;
    usb_bdt[bd].stat = (uint8_t)(st & ~UOWN);
    transaction_done((uint8_t)ep, 1);
    return n;
}

static int sie_out(int ep, int bd, const uint8_t *d, int n)
{
    uint8_t st = usb_bdt[bd].stat;
    if (!(st & UOWN)) return -1;
    if (st & BSTALL) return -2;
    volatile uint8_t *b = buf_at(bd_addr(bd));
    CHECK(b != NULL);
    for (int k = 0; k < n && b; k++) b[k] = d[k];
    usb_bdt[bd].cnt = (uint8_t)n;
    usb_bdt[bd].stat = (uint8_t)((0x01 << 2) | (st & DTS)); /* PID OUT */
    transaction_done((uint8_t)ep, 0);
    return n;
}

/* A control read through the SIE model. */
static int control_read(uint8_t bm, uint8_t req, uint16_t v, uint16_t i, uint16_t len, uint8_t *out)
{
    sie_setup(bm, req, v, i, len);
    int total = 0, expect = 1;
    for (int k = 0; k < 64; k++) {
        int d1 = 0;
        int n = sie_in(0, 1, out + total, &d1);
        if (n == -2) return -2;
        if (n < 0) {
            CHECK(0);
            return total;
        }
        CHECK_EQ(d1, expect);
        expect ^= 1;
        total += n;
        if (n < (int)USB_EP0_SIZE || total >= len) break;
    }
    CHECK_EQ(sie_out(0, 0, NULL, 0), 0); /* status stage */
    return total;
}

static int control_nodata(uint8_t bm, uint8_t req, uint16_t v, uint16_t i)
{
    uint8_t tmp[8];
    int d1 = 0;
    sie_setup(bm, req, v, i, 0);
    int n = sie_in(0, 1, tmp, &d1);
    if (n == -2) return -2;
    CHECK_EQ(n, 0);
    CHECK_EQ(d1, 1);
    return n;
}

static void test_enumerate_and_bulk(void)
{
    uint8_t buf[256];
    memset((void *)hmv_sfr, 0, sizeof hmv_sfr);
    usb_init();
    CHECK_EQ(UCFG, 0x14);        /* pull-up, full speed */
    CHECK_EQ(UCON & 0x08, 0x08); /* USBEN */
    bus_reset();
    CHECK_EQ(UEP0, 0x16);
    CHECK_EQ(UADDR, 0);
    CHECK_EQ(UIRbits.URSTIF, 0);

    int n = control_read(0x80, 6, 0x0100, 0, 64, buf);
    CHECK_EQ(n, 18);
    CHECK(memcmp(buf, usb_device_desc, 18) == 0);

    CHECK_EQ(control_nodata(0x00, 5, 9, 0), 0);
    CHECK_EQ(UADDR, 9); /* after the status stage */

    n = control_read(0x80, 6, 0x0200, 0, 255, buf);
    CHECK_EQ(n, USB_CONFIG_DESC_SIZE);
    CHECK(memcmp(buf, usb_config_desc, USB_CONFIG_DESC_SIZE) == 0);

    /* unsupported: stall on EP0 IN, then the next SETUP works */
    CHECK_EQ(control_read(0x80, 6, 0x0600, 0, 10, buf), -2);
    n = control_read(0xA1, 0x21, 0, 0, 7, buf);
    CHECK_EQ(n, 7);

    CHECK(!usb_configured());
    CHECK_EQ(control_nodata(0x00, 9, 1, 0), 0);
    CHECK(usb_configured());
    CHECK_EQ(UEP1, 0x1A);
    CHECK_EQ(UEP2, 0x1E);
    CHECK(usb_bdt[4].stat & UOWN); /* EP2 OUT armed */

    /* bulk OUT: two packets, DATA0 then DATA1 */
    uint8_t msg[70];
    for (int k = 0; k < 70; k++) msg[k] = (uint8_t)(k * 7);
    CHECK_EQ(usb_bdt[4].stat & DTS, 0);
    CHECK_EQ(sie_out(2, 4, msg, 64), 64);
    /* handed over a few bytes per poll; meanwhile the SIE answers NAK */
    CHECK(app_rx_n <= (int)USB_RX_BYTES_PER_POLL);
    CHECK_EQ(sie_out(2, 4, msg + 64, 6), -1);
    int polls = 0;
    while (usb_rx_pending() && polls < 100) {
        int before = app_rx_n;
        usb_poll();
        CHECK(app_rx_n - before <= (int)USB_RX_BYTES_PER_POLL);
        polls++;
    }
    CHECK_EQ(app_rx_n, 64);
    CHECK(polls >= 64 / (int)USB_RX_BYTES_PER_POLL - 1);
    CHECK_EQ(usb_bdt[4].stat & DTS, DTS);
    CHECK_EQ(sie_out(2, 4, msg + 64, 6), 6);
    while (usb_rx_pending()) usb_poll();
    CHECK_EQ(app_rx_n, 70);
    CHECK(memcmp(app_rx, msg, 70) == 0);

    /* bulk IN: 100 queued bytes leave as 63 + 37 (short packets), DATA0/1 */
    uint8_t reply[100];
    for (int k = 0; k < 100; k++) reply[k] = (uint8_t)(255 - k);
    usb_cdc_send(reply, 64);
    usb_cdc_send(reply + 64, 36);
    usb_poll();
    int d1 = -1;
    n = sie_in(2, 5, buf, &d1);
    CHECK_EQ(n, 63);
    CHECK_EQ(d1, 0);
    usb_poll();
    n = sie_in(2, 5, buf + 63, &d1);
    CHECK_EQ(n, 37);
    CHECK_EQ(d1, 1);
    CHECK(memcmp(buf, reply, 100) == 0);
    usb_poll();
    CHECK_EQ(sie_in(2, 5, buf, &d1), -1); /* nothing more: NAK */

    /* halt EP2 IN, clear it: toggle back to DATA0 */
    CHECK_EQ(control_nodata(0x02, 3, 0, 0x82), 0);
    CHECK_EQ(sie_in(2, 5, buf, &d1), -2);
    CHECK_EQ(control_nodata(0x02, 1, 0, 0x82), 0);
    usb_cdc_send(reply, 5);
    usb_poll();
    CHECK_EQ(sie_in(2, 5, buf, &d1), 5);
    CHECK_EQ(d1, 0);

    /* bus reset while configured: wheels stopped, back to unconfigured */
    int stops = app_stops;
    bus_reset();
    CHECK(!usb_configured());
    CHECK_EQ(app_stops, stops + 1);
    CHECK_EQ(UADDR, 0);
    CHECK_EQ(UEP2, 0);

    /* suspend (IDLEIF) and resume (ACTVIF) */
    UIRbits.IDLEIF = 1;
    usb_poll();
    CHECK_EQ(UCONbits.SUSPND, 1);
    UIRbits.ACTVIF = 1;
    usb_poll();
    CHECK_EQ(UCONbits.SUSPND, 0);
    CHECK_EQ(UIRbits.ACTVIF, 0);
}

int main(void)
{
    RUN(test_enumerate_and_bulk);
    return check_summary("test_usb_sie");
}
