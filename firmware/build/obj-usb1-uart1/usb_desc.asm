;--------------------------------------------------------
; File Created by SDCC : free open source ANSI-C Compiler
; Version 4.2.0 #13081 (Linux)
;--------------------------------------------------------
; PIC16 port for the Microchip 16-bit core micros
;--------------------------------------------------------
	list	p=18f4550
	radix	dec


;--------------------------------------------------------
; public variables in this module
;--------------------------------------------------------
	global	_usb_string_desc
	global	_usb_device_desc
	global	_usb_config_desc

;--------------------------------------------------------
; extern variables in this module
;--------------------------------------------------------
	extern	__gptrput3
	extern	__gptrget3
	extern	__gptrget1
	extern	__gptrput1

;--------------------------------------------------------
;	Equates to used internal registers
;--------------------------------------------------------
STATUS	equ	0xfd8
PCL	equ	0xff9
PCLATH	equ	0xffa
PCLATU	equ	0xffb
WREG	equ	0xfe8
TBLPTRL	equ	0xff6
FSR0L	equ	0xfe9
FSR1L	equ	0xfe1
FSR2L	equ	0xfd9
POSTDEC1	equ	0xfe5
PREINC1	equ	0xfe4
PLUSW2	equ	0xfdb
PRODL	equ	0xff3
PRODH	equ	0xff4


; Internal registers
.registers	udata_ovr	0x0000
r0x00	res	1
r0x01	res	1
r0x02	res	1
r0x03	res	1
r0x04	res	1
r0x05	res	1
r0x06	res	1
r0x07	res	1
r0x08	res	1

;--------------------------------------------------------
; global & static initialisations
;--------------------------------------------------------
; I code from now on!
; ; Starting pCode block
S_usb_desc__usb_string_desc	code
_usb_string_desc:
;	.line	52; src/usb_desc.c	uint8_t usb_string_desc(uint8_t index, const uint8_t **desc, uint8_t *len)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x06, POSTDEC1
	MOVFF	r0x07, POSTDEC1
	MOVFF	r0x08, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
	MOVLW	0x06
	MOVFF	PLUSW2, r0x04
	MOVLW	0x07
	MOVFF	PLUSW2, r0x05
	MOVLW	0x08
	MOVFF	PLUSW2, r0x06
;	.line	54; src/usb_desc.c	switch (index) {
	MOVLW	0x04
	SUBWF	r0x00, W
	BTFSC	STATUS, 0
	BRA	_00109_DS_
	CLRF	PCLATH
	CLRF	PCLATU
	RLCF	r0x00, W
	RLCF	PCLATH, F
	RLCF	WREG, W
	RLCF	PCLATH, F
	ANDLW	0xfc
	ADDLW	LOW(_00118_DS_)
	MOVWF	POSTDEC1
	MOVLW	HIGH(_00118_DS_)
	ADDWFC	PCLATH, F
	MOVLW	UPPER(_00118_DS_)
	ADDWFC	PCLATU, F
	MOVF	PREINC1, W
	MOVWF	PCL
_00118_DS_:
	GOTO	_00105_DS_
	GOTO	_00106_DS_
	GOTO	_00107_DS_
	GOTO	_00108_DS_
_00105_DS_:
;	.line	55; src/usb_desc.c	case 0: *desc = str0; break;
	MOVLW	UPPER(_str0)
	MOVWF	r0x08
	MOVLW	HIGH(_str0)
	MOVWF	r0x07
	MOVLW	LOW(_str0)
	MOVWF	r0x00
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x07, PRODH
	MOVFF	r0x08, TBLPTRL
	MOVFF	r0x01, FSR0L
	MOVFF	r0x02, PRODL
	MOVF	r0x03, W
	CALL	__gptrput3
	BRA	_00110_DS_
_00106_DS_:
;	.line	56; src/usb_desc.c	case 1: *desc = str1; break;
	MOVLW	UPPER(_str1)
	MOVWF	r0x08
	MOVLW	HIGH(_str1)
	MOVWF	r0x07
	MOVLW	LOW(_str1)
	MOVWF	r0x00
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x07, PRODH
	MOVFF	r0x08, TBLPTRL
	MOVFF	r0x01, FSR0L
	MOVFF	r0x02, PRODL
	MOVF	r0x03, W
	CALL	__gptrput3
	BRA	_00110_DS_
_00107_DS_:
;	.line	57; src/usb_desc.c	case 2: *desc = str2; break;
	MOVLW	UPPER(_str2)
	MOVWF	r0x08
	MOVLW	HIGH(_str2)
	MOVWF	r0x07
	MOVLW	LOW(_str2)
	MOVWF	r0x00
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x07, PRODH
	MOVFF	r0x08, TBLPTRL
	MOVFF	r0x01, FSR0L
	MOVFF	r0x02, PRODL
	MOVF	r0x03, W
	CALL	__gptrput3
	BRA	_00110_DS_
_00108_DS_:
;	.line	58; src/usb_desc.c	case 3: *desc = str3; break;
	MOVLW	UPPER(_str3)
	MOVWF	r0x08
	MOVLW	HIGH(_str3)
	MOVWF	r0x07
	MOVLW	LOW(_str3)
	MOVWF	r0x00
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x07, PRODH
	MOVFF	r0x08, TBLPTRL
	MOVFF	r0x01, FSR0L
	MOVFF	r0x02, PRODL
	MOVF	r0x03, W
	CALL	__gptrput3
	BRA	_00110_DS_
_00109_DS_:
;	.line	59; src/usb_desc.c	default: return 0;
	CLRF	WREG
	BRA	_00111_DS_
_00110_DS_:
;	.line	61; src/usb_desc.c	*len = (*desc)[0];
	MOVFF	r0x01, FSR0L
	MOVFF	r0x02, PRODL
	MOVF	r0x03, W
	CALL	__gptrget3
	MOVWF	r0x01
	MOVFF	PRODL, r0x02
	MOVFF	PRODH, r0x03
	MOVFF	r0x01, FSR0L
	MOVFF	r0x02, PRODL
	MOVF	r0x03, W
	CALL	__gptrget1
	MOVWF	r0x01
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, PRODL
	MOVF	r0x06, W
	CALL	__gptrput1
;	.line	62; src/usb_desc.c	return 1;
	MOVLW	0x01
_00111_DS_:
;	.line	63; src/usb_desc.c	}
	MOVFF	PREINC1, r0x08
	MOVFF	PREINC1, r0x07
	MOVFF	PREINC1, r0x06
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block for Ival
	code
_usb_device_desc:
	DB	0x12, 0x01, 0x00, 0x02, 0x02, 0x00, 0x00, 0x08, 0x09, 0x12, 0x01, 0x00
	DB	0x00, 0x01, 0x01, 0x02, 0x03, 0x01
; ; Starting pCode block for Ival
_usb_config_desc:
	DB	0x09, 0x02, 0x43, 0x00, 0x02, 0x01, 0x00, 0x80, 0xfa, 0x09, 0x04, 0x00
	DB	0x00, 0x01, 0x02, 0x02, 0x01, 0x00, 0x05, 0x24, 0x00, 0x10, 0x01, 0x05
	DB	0x24, 0x01, 0x00, 0x01, 0x04, 0x24, 0x02, 0x02, 0x05, 0x24, 0x06, 0x00
	DB	0x01, 0x07, 0x05, 0x81, 0x03, 0x10, 0x00, 0xff, 0x09, 0x04, 0x01, 0x00
	DB	0x02, 0x0a, 0x00, 0x00, 0x00, 0x07, 0x05, 0x02, 0x02, 0x40, 0x00, 0x00
	DB	0x07, 0x05, 0x82, 0x02, 0x40, 0x00, 0x00
; ; Starting pCode block for Ival
_str0:
	DB	0x04, 0x03, 0x09, 0x04
; ; Starting pCode block for Ival
_str1:
	DB	0x12, 0x03, 0x68, 0x00, 0x61, 0x00, 0x72, 0x00, 0x6d, 0x00, 0x6f, 0x00
	DB	0x6e, 0x00, 0x61, 0x00, 0x76, 0x00
; ; Starting pCode block for Ival
_str2:
	DB	0x28, 0x03, 0x68, 0x00, 0x61, 0x00, 0x72, 0x00, 0x6d, 0x00, 0x6f, 0x00
	DB	0x6e, 0x00, 0x61, 0x00, 0x76, 0x00, 0x20, 0x00, 0x72, 0x00, 0x6f, 0x00
	DB	0x62, 0x00, 0x6f, 0x00, 0x74, 0x00, 0x20, 0x00, 0x62, 0x00, 0x61, 0x00
	DB	0x73, 0x00, 0x65, 0x00
; ; Starting pCode block for Ival
_str3:
	DB	0x0a, 0x03, 0x30, 0x00, 0x30, 0x00, 0x30, 0x00, 0x31, 0x00


; Statistics:
; code size:	  440 (0x01b8) bytes ( 0.34%)
;           	  220 (0x00dc) words
; udata size:	    0 (0x0000) bytes ( 0.00%)
; access size:	    9 (0x0009) bytes


	end
