/* usb_ctrl.h - USB endpoint-0 control-request state machine (chapter 9
 * standard requests and the CDC-ACM class requests), hardware independent.
 *
 * The hardware layer reports three events: a SETUP packet, the completion of
 * an IN packet on endpoint 0, and an OUT data packet on endpoint 0. */
#ifndef HMV_USB_CTRL_H
#define HMV_USB_CTRL_H

#include <stdint.h>

/* Control transfer stages */
#define USBC_IDLE       0u
#define USBC_DATA_IN    1u /* sending the data stage                      */
#define USBC_DATA_OUT   2u /* receiving the data stage                    */
#define USBC_STATUS_IN  3u /* zero-length IN status packet queued          */
#define USBC_STATUS_OUT 4u /* waiting for the host's zero-length OUT status */
#define USBC_STALLED    5u

/* Requests */
#define USB_REQ_GET_STATUS             0x00u
#define USB_REQ_CLEAR_FEATURE          0x01u
#define USB_REQ_SET_FEATURE            0x03u
#define USB_REQ_SET_ADDRESS            0x05u
#define USB_REQ_GET_DESCRIPTOR         0x06u
#define USB_REQ_GET_CONFIGURATION      0x08u
#define USB_REQ_SET_CONFIGURATION      0x09u
#define USB_REQ_GET_INTERFACE          0x0Au
#define USB_REQ_SET_INTERFACE          0x0Bu
#define CDC_REQ_SET_LINE_CODING        0x20u
#define CDC_REQ_GET_LINE_CODING        0x21u
#define CDC_REQ_SET_CONTROL_LINE_STATE 0x22u
#define CDC_REQ_SEND_BREAK             0x23u

#define USB_DESC_DEVICE        1u
#define USB_DESC_CONFIGURATION 2u
#define USB_DESC_STRING        3u

typedef struct {
    uint8_t stage;
    const uint8_t *src; /* next data-stage byte (flash or RAM) */
    uint16_t remaining; /* data-stage bytes still to send      */
    uint8_t zlp;        /* a zero-length packet ends the data stage */
    uint8_t toggle;     /* DATA0/1 of the next IN packet        */
    uint8_t request;    /* bRequest of the transfer in progress */
    uint8_t out_expected;
    uint8_t out_count;
    uint8_t new_address; /* applied after the status stage, 0xFF = none */
    uint8_t address;
    uint8_t configuration;
    uint8_t reply[2]; /* small data-stage replies (GET_STATUS, ...) */
    uint8_t out_buf[7];
    uint8_t line_coding[7]; /* dwDTERate (LE), bCharFormat, bParityType, bDataBits */
    uint16_t line_state;    /* bit 0 DTR, bit 1 RTS */
    uint8_t line_coding_changed;
} usbc_t;

extern usbc_t usbc;

/* Bus reset: address 0, unconfigured, default line coding 115200 8N1. */
void usbc_reset(void);
void usbc_setup(const uint8_t *pkt); /* 8 bytes */
void usbc_in_done(void);
void usbc_out(const uint8_t *data, uint8_t len);

#endif
