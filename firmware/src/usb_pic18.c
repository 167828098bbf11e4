/* usb_pic18.c - PIC18F4550 USB SIE hardware layer (usb_hw.h) and the CDC data
 * path. No ping-pong buffering; buffer descriptors and endpoint buffers live
 * in USB RAM (bank 4, 0x400..0x4FF), placed at fixed addresses. */
#include <stdint.h>
#include "pic18.h"
#include "app.h"
#include "usb_ctrl.h"
#include "usb_desc.h"
#include "usb_hw.h"
#include "usb_pic18.h"

/* Buffer descriptor status bits (CPU view) */
#define BD_UOWN      0x80u
#define BD_DTS       0x40u
#define BD_DTSEN     0x08u
#define BD_BSTALL    0x04u
#define BD_PID(stat) (((stat) >> 2) & 0x0Fu)
#define PID_SETUP    0x0Du

typedef struct {
    uint8_t stat;
    uint8_t cnt;
    uint8_t adrl;
    uint8_t adrh;
} bd_t;

/* BDT: EP0 OUT, EP0 IN, EP1 OUT (unused), EP1 IN, EP2 OUT, EP2 IN */
#define EP0_OUT_ADDR 0x420u
#define EP0_IN_ADDR  0x428u
#define EP1_IN_ADDR  0x430u /* notifications are never sent: no buffer */
#define EP2_OUT_ADDR 0x440u
#define EP2_IN_ADDR  0x480u
volatile __at(0x400) bd_t usb_bdt[6];
volatile __at(EP0_OUT_ADDR) uint8_t ep0_out_buf[USB_EP0_SIZE];
volatile __at(EP0_IN_ADDR) uint8_t ep0_in_buf[USB_EP0_SIZE];
volatile __at(EP2_OUT_ADDR) uint8_t ep2_out_buf[USB_CDC_BULK_SIZE];
volatile __at(EP2_IN_ADDR) uint8_t ep2_in_buf[USB_CDC_BULK_SIZE];

#define BD_EP0_OUT usb_bdt[0]
#define BD_EP0_IN  usb_bdt[1]
#define BD_EP1_IN  usb_bdt[3]
#define BD_EP2_OUT usb_bdt[4]
#define BD_EP2_IN  usb_bdt[5]

#define UEP_CONTROL 0x16u /* EPHSHK | EPOUTEN | EPINEN          */
#define UEP_IN_ONLY 0x1Au /* EPHSHK | EPCONDIS | EPINEN         */
#define UEP_IN_OUT  0x1Eu /* EPHSHK | EPCONDIS | EPOUTEN | EPINEN */

#define TX_SIZE 128u /* power of two, <= 256 */
static uint8_t tx_buf[TX_SIZE];
static uint8_t tx_head;
static uint8_t tx_tail;
static uint8_t ep2_in_toggle;
static uint8_t ep2_out_toggle;
static uint8_t halted; /* bit 0: EP1 IN, bit 1: EP2 OUT, bit 2: EP2 IN */
static uint8_t setup_pkt[8];
static uint8_t suspended;
/* A received bulk OUT packet is handed to the application a few bytes per
 * usb_poll(); until it is consumed the buffer stays with the CPU and the SIE
 * answers NAK (the host waits: no byte is lost, and a pass stays short). */
static uint8_t ep2_out_len;
static uint8_t ep2_out_pos;

static void arm_ep0_out(void)
{
    BD_EP0_OUT.cnt = USB_EP0_SIZE;
    BD_EP0_OUT.adrl = (uint8_t)(EP0_OUT_ADDR & 0xFFu);
    BD_EP0_OUT.adrh = (uint8_t)(EP0_OUT_ADDR >> 8);
    BD_EP0_OUT.stat = BD_UOWN;
}

static void arm_ep2_out(void)
{
    BD_EP2_OUT.cnt = USB_CDC_BULK_SIZE;
    BD_EP2_OUT.adrl = (uint8_t)(EP2_OUT_ADDR & 0xFFu);
    BD_EP2_OUT.adrh = (uint8_t)(EP2_OUT_ADDR >> 8);
    BD_EP2_OUT.stat = (uint8_t)(BD_UOWN | BD_DTSEN | (ep2_out_toggle ? BD_DTS : 0u));
}

/* ---- usb_hw.h ---------------------------------------------------------------- */
void usbhw_ep0_send(const uint8_t *data, uint8_t len, uint8_t data1)
{
    uint8_t i;
    for (i = 0; i < len; i++) { ep0_in_buf[i] = data[i]; }
    BD_EP0_IN.cnt = len;
    BD_EP0_IN.adrl = (uint8_t)(EP0_IN_ADDR & 0xFFu);
    BD_EP0_IN.adrh = (uint8_t)(EP0_IN_ADDR >> 8);
    BD_EP0_IN.stat = (uint8_t)(BD_UOWN | BD_DTSEN | (data1 ? BD_DTS : 0u));
}

void usbhw_ep0_stall(void)
{
    BD_EP0_IN.cnt = 0;
    BD_EP0_IN.stat = (uint8_t)(BD_UOWN | BD_BSTALL);
}

void usbhw_set_address(uint8_t addr) { UADDR = addr; }

void usbhw_configure(uint8_t config)
{
    halted = 0;
    ep2_out_len = 0;
    ep2_out_pos = 0;
    tx_head = tx_tail = 0;
    ep2_in_toggle = 0;
    ep2_out_toggle = 0;
    BD_EP1_IN.stat = 0;
    BD_EP2_IN.stat = 0;
    BD_EP2_OUT.stat = 0;
    if (config) {
        BD_EP1_IN.adrl = (uint8_t)(EP1_IN_ADDR & 0xFFu);
        BD_EP1_IN.adrh = (uint8_t)(EP1_IN_ADDR >> 8);
        BD_EP2_IN.adrl = (uint8_t)(EP2_IN_ADDR & 0xFFu);
        BD_EP2_IN.adrh = (uint8_t)(EP2_IN_ADDR >> 8);
        arm_ep2_out();
        UEP1 = UEP_IN_ONLY;
        UEP2 = UEP_IN_OUT;
    } else {
        UEP1 = 0;
        UEP2 = 0;
    }
}

static uint8_t halt_bit(uint8_t ep)
{
    if (ep == USB_CDC_NOTIFY_EP) return 0x01u;
    if (ep == USB_CDC_OUT_EP) return 0x02u;
    if (ep == USB_CDC_IN_EP) return 0x04u;
    return 0;
}

uint8_t usbhw_ep_halted(uint8_t ep) { return (uint8_t)((halted & halt_bit(ep)) != 0u); }

void usbhw_ep_set_halt(uint8_t ep, uint8_t halt)
{
    uint8_t bit = halt_bit(ep);
    if (halt) {
        halted |= bit;
        if (ep == USB_CDC_OUT_EP) {
            BD_EP2_OUT.stat = (uint8_t)(BD_UOWN | BD_BSTALL);
        } else if (ep == USB_CDC_IN_EP) {
            BD_EP2_IN.stat = (uint8_t)(BD_UOWN | BD_BSTALL);
        } else {
            BD_EP1_IN.stat = (uint8_t)(BD_UOWN | BD_BSTALL);
        }
    } else {
        /* Clearing the halt resets the data toggle to DATA0. */
        halted &= (uint8_t)~bit;
        if (ep == USB_CDC_OUT_EP) {
            BD_EP2_OUT.stat = 0;
            ep2_out_toggle = 0;
            arm_ep2_out();
        } else if (ep == USB_CDC_IN_EP) {
            BD_EP2_IN.stat = 0;
            ep2_in_toggle = 0;
        } else {
            BD_EP1_IN.stat = 0;
        }
    }
}

/* ---- CDC data ------------------------------------------------------------------ */
uint8_t usb_configured(void) { return (uint8_t)(usbc.configuration != 0u); }

void usb_cdc_send(const uint8_t HMV_NEAR *data, uint8_t len)
{
    uint8_t i;
    if (!usb_configured()) { return; }
    for (i = 0; i < len; i++) {
        if ((uint8_t)(tx_head - tx_tail) >= TX_SIZE) { return; /* host not reading: drop */ }
        tx_buf[tx_head & (TX_SIZE - 1u)] = data[i];
        tx_head++;
    }
}

static void pump_tx(void)
{
    uint8_t n = 0;
    if (!usb_configured() || (halted & 0x04u) || (BD_EP2_IN.stat & BD_UOWN)) { return; }
    /* At most 63 bytes: a short packet ends the host's read at once. */
    while (tx_head != tx_tail && n < (uint8_t)(USB_CDC_BULK_SIZE - 1u)) {
        ep2_in_buf[n] = tx_buf[tx_tail & (TX_SIZE - 1u)];
        tx_tail++;
        n++;
    }
    if (n == 0u) { return; }
    BD_EP2_IN.cnt = n;
    BD_EP2_IN.stat = (uint8_t)(BD_UOWN | BD_DTSEN | (ep2_in_toggle ? BD_DTS : 0u));
    ep2_in_toggle ^= 1u;
}

/* ---- SIE events ------------------------------------------------------------------ */
static void bus_reset(void)
{
    if (usb_configured()) { app_stop(HMV_STATUS_ERROR_STOP); /* host gone: stop the wheels */ }
    UEIR = 0;
    UEP1 = 0;
    UEP2 = 0;
    UADDR = 0;
    while (UIRbits.TRNIF) { UIRbits.TRNIF = 0; /* flush the USTAT FIFO */ }
    usbc_reset();
    usbhw_configure(0);
    BD_EP0_IN.stat = 0;
    arm_ep0_out();
    UEP0 = UEP_CONTROL;
    UCONbits.PKTDIS = 0;
}

static void transaction(uint8_t ustat)
{
    uint8_t ep = (uint8_t)((ustat >> 3) & 0x0Fu);
    uint8_t in = (uint8_t)(ustat & 0x04u);
    uint8_t i;
    uint8_t n;

    if (ep == 0u) {
        if (in) {
            usbc_in_done();
            return;
        }
        n = BD_EP0_OUT.cnt;
        if (BD_PID(BD_EP0_OUT.stat) == PID_SETUP) {
            for (i = 0; i < 8u; i++) { setup_pkt[i] = ep0_out_buf[i]; }
            BD_EP0_IN.stat = 0; /* abandon anything still queued on IN */
            arm_ep0_out();
            usbc_setup(setup_pkt);
            UCONbits.PKTDIS = 0; /* the SIE holds packets after a SETUP */
        } else {
            for (i = 0; i < n && i < 8u; i++) { setup_pkt[i] = ep0_out_buf[i]; }
            arm_ep0_out();
            usbc_out(setup_pkt, n);
        }
        return;
    }
    if (ep == 2u && !in) {
        ep2_out_len = BD_EP2_OUT.cnt;
        ep2_out_pos = 0;
        ep2_out_toggle ^= 1u;
        if (ep2_out_len == 0u) { arm_ep2_out(); }
    }
    /* EP2 IN completions are picked up by pump_tx (UOWN cleared). */
}

void usb_init(void)
{
    UCON = 0;
    UIE = 0;
    UEIE = 0;
    UCFG = 0x14; /* on-chip pull-up, full speed, no ping-pong */
    suspended = 0;
    usbc_reset();
    UCON = 0x08; /* USBEN: attach */
}

uint8_t usb_poll(void)
{
    uint8_t guard;
    uint8_t handed = 0;
    /* Nothing flagged, nothing received or queued: the common pass is short. */
    if (UIR == 0u && ep2_out_len == 0u && tx_head == tx_tail) { return 0; }
    if (UIRbits.ACTVIF) {
        if (suspended) {
            UCONbits.SUSPND = 0;
            suspended = 0;
        }
        for (guard = 0; UIRbits.ACTVIF && guard < 8u; guard++) { UIRbits.ACTVIF = 0; }
    }
    if (suspended) { return 0; }
    if (UIRbits.URSTIF) {
        bus_reset();
        UIRbits.URSTIF = 0;
    }
    if (UIRbits.IDLEIF) {
        /* No bus activity for 3 ms: suspended (or unplugged). */
        if (usb_configured()) { app_stop(HMV_STATUS_ERROR_STOP); }
        UIRbits.IDLEIF = 0;
        UCONbits.SUSPND = 1;
        suspended = 1;
        return 0;
    }
    if (UIRbits.STALLIF) {
        UEP0bits.EPSTALL = 0;
        UIRbits.STALLIF = 0;
    }
    if (UIRbits.UERRIF) {
        UEIR = 0;
        UIRbits.UERRIF = 0;
    }
    if (UIRbits.SOFIF) { UIRbits.SOFIF = 0; }
    /* EP0 keeps working while a received packet is consumed: no second EP2
     * OUT transaction can complete meanwhile, its buffer being the CPU's. */
    for (guard = 0; UIRbits.TRNIF && guard < 4u; guard++) {
        uint8_t st = USTAT;
        UIRbits.TRNIF = 0;
        transaction(st);
    }
    if (ep2_out_len != 0u) {
        for (guard = 0; guard < USB_RX_BYTES_PER_POLL && ep2_out_pos < ep2_out_len; guard++) {
            usb_cdc_rx_byte(ep2_out_buf[ep2_out_pos]);
            ep2_out_pos++;
            handed++;
        }
        if (ep2_out_pos >= ep2_out_len) {
            ep2_out_len = 0;
            arm_ep2_out();
        }
    }
    pump_tx();
    return handed;
}

uint8_t usb_rx_pending(void) { return ep2_out_len; }
