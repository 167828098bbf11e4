; int_latch.asm - how gpsim 0.31 treats an INT1 edge that arrives while a
; high-priority interrupt routine runs (firmware.gpsim.intlatch).
;
; High priority: Timer0 overflow every 2048 cycles, a routine that spins for
; about 600 cycles. Low priority: INT1 (RB1) rising edges, counted in CNT_L /
; CNT_H. On the PIC18 an edge sets INT1IF whatever the CPU does, and the low
; routine runs once the high one returns: every edge is counted (at most one
; per routine run). A simulator that drops edges during the high routine
; counts fewer. With BUSY = 0 the high routine is disabled (the control run).
        list    p=18f4550
        include <p18f4550.inc>
        CONFIG  FOSC = HS, WDT = OFF, LVP = OFF, PBADEN = OFF, MCLRE = ON, XINST = OFF

CNT_L   equ     0x20
CNT_H   equ     0x21
SPIN    equ     0x22

        org     0x0000
        goto    start

        org     0x0008                  ; high priority: Timer0
        bcf     INTCON, TMR0IF
        movlw   d'200'
        movwf   SPIN
spin:   decfsz  SPIN, f
        bra     spin
        retfie  FAST

        org     0x0018                  ; low priority: INT1
        bcf     INTCON3, INT1IF
        incf    CNT_L, f
        btfsc   STATUS, Z
        incf    CNT_H, f
        retfie

start:  clrf    CNT_L
        clrf    CNT_H
        bsf     RCON, IPEN
        bsf     INTCON2, INTEDG1        ; INT1 on rising edges, low priority
        bcf     INTCON3, INT1IP
        bcf     INTCON3, INT1IF
        bsf     INTCON3, INT1IE
        movlw   b'11000010'             ; Timer0 on, 8 bits, Fosc/4, 1:8
        movwf   T0CON
        bsf     INTCON2, TMR0IP
        bcf     INTCON, TMR0IF
#if BUSY
        bsf     INTCON, TMR0IE
#endif
        bsf     INTCON, GIEH
        bsf     INTCON, GIEL
idle:   bra     idle
        end
