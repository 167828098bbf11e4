/* pic18.h - PIC18F4550 pin map and small helpers shared by the PIC sources. */
#ifndef HMV_PIC18_H
#define HMV_PIC18_H

#include "pic18f4550.h"

/* Pin map (see docs/firmware.md):
 *   RD0  left servo signal        RD1  right servo signal
 *   RD2  servo power switch (1 = on)   RD3  heartbeat LED
 *   RB1/INT1 left encoder         RB2/INT2 right encoder
 *   RC6/TX, RC7/RX  EUSART 115200 8N1
 *   RC4/D-, RC5/D+  USB           (VUSB: 220 nF to ground) */
#define PIN_SERVO_LEFT  LATDbits.LATD0
#define PIN_SERVO_RIGHT LATDbits.LATD1
#define PIN_SERVO_POWER LATDbits.LATD2
#define PIN_LED         LATDbits.LATD3

#define CLRWDT() __asm__("clrwdt")

/* Mask / unmask the low-priority interrupts (encoders, EUSART). */
#define LOW_IRQ_OFF() (INTCONbits.GIEL = 0)
#define LOW_IRQ_ON()  (INTCONbits.GIEL = 1)

#endif
