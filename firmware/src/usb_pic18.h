/* usb_pic18.h - CDC-ACM transport on the PIC18F4550 USB SIE (polled). */
#ifndef HMV_USB_PIC18_H
#define HMV_USB_PIC18_H
#include <stdint.h>
#include "hmv_protocol.h"

void usb_init(void);
/* Received bulk OUT bytes handed to the application per usb_poll(). */
#define USB_RX_BYTES_PER_POLL 4u

/* Service the SIE: bus events, endpoint 0, received and queued CDC data
 * (bounded work per call). Returns the number of received bytes handed to
 * the application (usb_cdc_rx_byte) by this call. */
uint8_t usb_poll(void);
/* Bytes of a received packet still to hand to the application. */
uint8_t usb_rx_pending(void);
/* Queue bytes for the bulk IN endpoint (dropped if not configured or full). */
void usb_cdc_send(const uint8_t HMV_NEAR *data, uint8_t len);
uint8_t usb_configured(void);

/* Provided by the application: one byte received on the bulk OUT endpoint. */
void usb_cdc_rx_byte(uint8_t b);

#endif
