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
	global	_hmv_put_u16
	global	_hmv_put_u32
	global	_hmv_get_u16
	global	_hmv_get_u32
	global	_hmv_crc16_update
	global	_hmv_crc16
	global	_hmv_type_payload_len
	global	_hmv_type_known
	global	_hmv_encode
	global	_hmv_encode_ack
	global	_hmv_encode_version
	global	_hmv_encode_encoders
	global	_hmv_encode_status
	global	_hmv_encode_error
	global	_hmv_decode_set_speed
	global	_hmv_decode_servo_power
	global	_hmv_decode_set_timeout
	global	_hmv_parser_init
	global	_hmv_parser_push
	global	_hmv_parser_next
	global	_hmv_parser_flush
	global	_hmv_parser_pending
	global	_hmv_parser_errors

;--------------------------------------------------------
; extern variables in this module
;--------------------------------------------------------
	extern	__gptrput1
	extern	__gptrget1
	extern	__gptrget4
	extern	__gptrget2
	extern	__gptrput2

;--------------------------------------------------------
;	Equates to used internal registers
;--------------------------------------------------------
STATUS	equ	0xfd8
WREG	equ	0xfe8
FSR0L	equ	0xfe9
FSR1L	equ	0xfe1
FSR2L	equ	0xfd9
POSTINC1	equ	0xfe6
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
r0x09	res	1
r0x0a	res	1
r0x0b	res	1
r0x0c	res	1
r0x0d	res	1
r0x0e	res	1
r0x0f	res	1
r0x10	res	1
r0x11	res	1
r0x12	res	1
r0x13	res	1
r0x14	res	1
r0x15	res	1
r0x16	res	1
r0x17	res	1
r0x18	res	1
r0x19	res	1
r0x1a	res	1
r0x1b	res	1
r0x1c	res	1
r0x1d	res	1
r0x1e	res	1

udata_hmv_protocol_0	udata
_hmv_encode_ack_p_65536_63	res	1

udata_hmv_protocol_1	udata
_hmv_encode_version_p_65536_65	res	4

udata_hmv_protocol_2	udata
_hmv_encode_encoders_p_65536_68	res	12

udata_hmv_protocol_3	udata
_hmv_encode_status_p_65536_71	res	16

udata_hmv_protocol_4	udata
_hmv_encode_error_p_65536_74	res	2

;--------------------------------------------------------
; global & static initialisations
;--------------------------------------------------------
; I code from now on!
; ; Starting pCode block
S_hmv_protocol__hmv_parser_errors	code
_hmv_parser_errors:
;	.line	448; protocol/hmv_protocol.c	hmv_counter_t hmv_parser_errors(const hmv_parser_t *p)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x06, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
;	.line	450; protocol/hmv_protocol.c	return (hmv_counter_t)(p->stats.crc_errors + p->stats.length_errors + p->stats.truncated);
	MOVLW	0x18
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVF	r0x00, W
	ADDLW	0x04
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	CALL	__gptrget2
	MOVWF	r0x03
	MOVFF	PRODL, r0x04
	MOVF	r0x00, W
	ADDLW	0x06
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	CALL	__gptrget2
	MOVFF	PRODL, r0x06
	ADDWF	r0x03, F
	MOVF	r0x06, W
	ADDWFC	r0x04, F
	MOVLW	0x08
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget2
	MOVFF	PRODL, r0x01
	ADDWF	r0x03, F
	MOVF	r0x01, W
	ADDWFC	r0x04, F
	MOVFF	r0x04, PRODL
	MOVF	r0x03, W
;	.line	451; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x06
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_parser_pending	code
_hmv_parser_pending:
;	.line	443; protocol/hmv_protocol.c	uint8_t hmv_parser_pending(const hmv_parser_t *p)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
;	.line	445; protocol/hmv_protocol.c	return p->count;
	MOVLW	0x17
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
; #	MOVWF	r0x00
; #	MOVF	r0x00, W
; #; info ==> [localregs] exit begin

;	.line	446; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_parser_flush	code
_hmv_parser_flush:
;	.line	428; protocol/hmv_protocol.c	uint8_t hmv_parser_flush(hmv_parser_t *p, hmv_frame_t *out)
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
	MOVFF	r0x09, POSTDEC1
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x0b, POSTDEC1
	MOVFF	r0x0c, POSTDEC1
	MOVFF	r0x0d, POSTDEC1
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
	MOVF	r0x00, W
	ADDLW	0x17
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x08
_00545_DS_:
;	.line	431; protocol/hmv_protocol.c	if (parse(p, out)) {
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_parse
	MOVWF	r0x09
	MOVLW	0x06
	ADDWF	FSR1L, F
	MOVF	r0x09, W
	BZ	_00541_DS_
;	.line	432; protocol/hmv_protocol.c	return 1;
	MOVLW	0x01
	BRA	_00547_DS_
_00541_DS_:
;	.line	434; protocol/hmv_protocol.c	if (p->count == 0u) {
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, PRODL
	MOVF	r0x08, W
	CALL	__gptrget1
	MOVWF	r0x09
	MOVF	r0x09, W
	BNZ	_00543_DS_
;	.line	435; protocol/hmv_protocol.c	return 0;
	CLRF	WREG
	BRA	_00547_DS_
_00543_DS_:
;	.line	438; protocol/hmv_protocol.c	p->stats.truncated++;
	MOVF	r0x00, W
	ADDLW	0x18
	MOVWF	r0x09
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x0b
	MOVLW	0x08
	ADDWF	r0x09, F
	MOVLW	0x00
	ADDWFC	r0x0a, F
	ADDWFC	r0x0b, F
	MOVFF	r0x09, FSR0L
	MOVFF	r0x0a, PRODL
	MOVF	r0x0b, W
	CALL	__gptrget2
	MOVWF	r0x0c
	MOVFF	PRODL, r0x0d
	INFSNZ	r0x0c, F
	INCF	r0x0d, F
	MOVFF	r0x0c, POSTDEC1
	MOVFF	r0x0d, PRODH
	MOVFF	r0x09, FSR0L
	MOVFF	r0x0a, PRODL
	MOVF	r0x0b, W
	CALL	__gptrput2
;	.line	439; protocol/hmv_protocol.c	drop(p, 1);
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_drop
	MOVLW	0x04
	ADDWF	FSR1L, F
	BRA	_00545_DS_
_00547_DS_:
;	.line	441; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x0d
	MOVFF	PREINC1, r0x0c
	MOVFF	PREINC1, r0x0b
	MOVFF	PREINC1, r0x0a
	MOVFF	PREINC1, r0x09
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

; ; Starting pCode block
S_hmv_protocol__hmv_parser_next	code
_hmv_parser_next:
;	.line	423; protocol/hmv_protocol.c	uint8_t hmv_parser_next(hmv_parser_t *p, hmv_frame_t *out)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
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
;	.line	425; protocol/hmv_protocol.c	return parse(p, out);
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_parse
	MOVWF	r0x00
	MOVLW	0x06
	ADDWF	FSR1L, F
	MOVF	r0x00, W
;	.line	426; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__parse	code
_parse:
;	.line	369; protocol/hmv_protocol.c	static uint8_t parse(hmv_parser_t *p, hmv_frame_t *out)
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
	MOVFF	r0x09, POSTDEC1
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x0b, POSTDEC1
	MOVFF	r0x0c, POSTDEC1
	MOVFF	r0x0d, POSTDEC1
	MOVFF	r0x0e, POSTDEC1
	MOVFF	r0x0f, POSTDEC1
	MOVFF	r0x10, POSTDEC1
	MOVFF	r0x11, POSTDEC1
	MOVFF	r0x12, POSTDEC1
	MOVFF	r0x13, POSTDEC1
	MOVFF	r0x14, POSTDEC1
	MOVFF	r0x15, POSTDEC1
	MOVFF	r0x16, POSTDEC1
	MOVFF	r0x17, POSTDEC1
	MOVFF	r0x18, POSTDEC1
	MOVFF	r0x19, POSTDEC1
	MOVFF	r0x1a, POSTDEC1
	MOVFF	r0x1b, POSTDEC1
	MOVFF	r0x1c, POSTDEC1
	MOVFF	r0x1d, POSTDEC1
	MOVFF	r0x1e, POSTDEC1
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
;	.line	378; protocol/hmv_protocol.c	while (p->count > 0u && p->buf[p->start] != HMV_SOF) {
	MOVF	r0x00, W
	ADDLW	0x16
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x08
	MOVF	r0x00, W
	ADDLW	0x17
	MOVWF	r0x09
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x0b
	MOVFF	r0x09, r0x0c
	MOVFF	r0x0a, r0x0d
	MOVFF	r0x0b, r0x0e
	MOVFF	r0x06, r0x0f
	MOVFF	r0x07, r0x10
	MOVFF	r0x08, r0x11
_00451_DS_:
	MOVFF	r0x09, FSR0L
	MOVFF	r0x0a, PRODL
	MOVF	r0x0b, W
	CALL	__gptrget1
	MOVWF	r0x12
	MOVF	r0x12, W
	BTFSC	STATUS, 2
	BRA	_00453_DS_
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, PRODL
	MOVF	r0x08, W
	CALL	__gptrget1
	MOVWF	r0x12
	CLRF	r0x13
	CLRF	r0x14
	MOVF	r0x00, W
	ADDWF	r0x12, F
	MOVF	r0x01, W
	ADDWFC	r0x13, F
	MOVF	r0x02, W
	ADDWFC	r0x14, F
	MOVFF	r0x12, FSR0L
	MOVFF	r0x13, PRODL
	MOVF	r0x14, W
	CALL	__gptrget1
; #	MOVWF	r0x12
; #	MOVF	r0x12, W
	XORLW	0xa5
	BZ	_00453_DS_
;	.line	379; protocol/hmv_protocol.c	p->stats.bytes_skipped++;
	MOVF	r0x00, W
	ADDLW	0x18
	MOVWF	r0x12
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x13
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x14
	MOVLW	0x02
	ADDWF	r0x12, F
	MOVLW	0x00
	ADDWFC	r0x13, F
	ADDWFC	r0x14, F
	MOVFF	r0x12, FSR0L
	MOVFF	r0x13, PRODL
	MOVF	r0x14, W
	CALL	__gptrget2
	MOVWF	r0x15
	MOVFF	PRODL, r0x16
	INFSNZ	r0x15, F
	INCF	r0x16, F
	MOVFF	r0x15, POSTDEC1
	MOVFF	r0x16, PRODH
	MOVFF	r0x12, FSR0L
	MOVFF	r0x13, PRODL
	MOVF	r0x14, W
	CALL	__gptrput2
;	.line	380; protocol/hmv_protocol.c	drop(p, 1);
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_drop
	MOVLW	0x04
	ADDWF	FSR1L, F
	BRA	_00451_DS_
_00453_DS_:
;	.line	382; protocol/hmv_protocol.c	if (p->count < 2u) {
	MOVFF	r0x0c, FSR0L
	MOVFF	r0x0d, PRODL
	MOVF	r0x0e, W
	CALL	__gptrget1
	MOVWF	r0x12
	MOVLW	0x02
	SUBWF	r0x12, W
	BC	_00455_DS_
;	.line	383; protocol/hmv_protocol.c	return 0;
	CLRF	WREG
	BRA	_00474_DS_
_00455_DS_:
;	.line	385; protocol/hmv_protocol.c	f = &p->buf[p->start];
	MOVFF	r0x0f, FSR0L
	MOVFF	r0x10, PRODL
	MOVF	r0x11, W
	CALL	__gptrget1
	MOVWF	r0x13
	CLRF	r0x14
	CLRF	r0x15
	MOVF	r0x00, W
	ADDWF	r0x13, F
	MOVF	r0x01, W
	ADDWFC	r0x14, F
	MOVF	r0x02, W
	ADDWFC	r0x15, F
;	.line	386; protocol/hmv_protocol.c	len = f[1];
	MOVF	r0x13, W
	ADDLW	0x01
	MOVWF	r0x16
	MOVLW	0x00
	ADDWFC	r0x14, W
	MOVWF	r0x17
	MOVLW	0x00
	ADDWFC	r0x15, W
	MOVWF	r0x18
	MOVFF	r0x16, FSR0L
	MOVFF	r0x17, PRODL
	CALL	__gptrget1
	MOVWF	r0x19
;	.line	387; protocol/hmv_protocol.c	if (len > HMV_MAX_PAYLOAD) {
	MOVLW	0x11
	SUBWF	r0x19, W
	BNC	_00457_DS_
;	.line	388; protocol/hmv_protocol.c	p->stats.length_errors++;
	MOVF	r0x00, W
	ADDLW	0x18
	MOVWF	r0x1a
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x1b
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x1c
	MOVLW	0x06
	ADDWF	r0x1a, F
	MOVLW	0x00
	ADDWFC	r0x1b, F
	ADDWFC	r0x1c, F
	MOVFF	r0x1a, FSR0L
	MOVFF	r0x1b, PRODL
	MOVF	r0x1c, W
	CALL	__gptrget2
	MOVWF	r0x1d
	MOVFF	PRODL, r0x1e
	INFSNZ	r0x1d, F
	INCF	r0x1e, F
	MOVFF	r0x1d, POSTDEC1
	MOVFF	r0x1e, PRODH
	MOVFF	r0x1a, FSR0L
	MOVFF	r0x1b, PRODL
	MOVF	r0x1c, W
	CALL	__gptrput2
;	.line	389; protocol/hmv_protocol.c	drop(p, 1);
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_drop
	MOVLW	0x04
	ADDWF	FSR1L, F
;	.line	390; protocol/hmv_protocol.c	continue;
	BRA	_00451_DS_
_00457_DS_:
;	.line	392; protocol/hmv_protocol.c	total = HMV_FRAME_SIZE(len);
	MOVLW	0x06
	ADDWF	r0x19, W
; #	MOVWF	r0x1a
; #	MOVF	r0x1a, W
;	.line	393; protocol/hmv_protocol.c	if (p->count < total) {
	MOVWF	r0x1a
	SUBWF	r0x12, W
	BC	_00459_DS_
;	.line	394; protocol/hmv_protocol.c	return 0;
	CLRF	WREG
	BRA	_00474_DS_
_00459_DS_:
;	.line	396; protocol/hmv_protocol.c	crc = hmv_crc16(&f[1], (uint8_t)(len + 3u));
	MOVLW	0x03
	ADDWF	r0x19, W
; #	MOVWF	r0x12
; #	MOVF	r0x12, W
	MOVWF	POSTDEC1
	MOVF	r0x18, W
	MOVWF	POSTDEC1
	MOVF	r0x17, W
	MOVWF	POSTDEC1
	MOVF	r0x16, W
	MOVWF	POSTDEC1
	CALL	_hmv_crc16
	MOVWF	r0x12
	MOVFF	PRODL, r0x16
	MOVLW	0x04
	ADDWF	FSR1L, F
;	.line	397; protocol/hmv_protocol.c	if (f[HMV_HEADER_SIZE + len] != (uint8_t)(crc >> 8) ||
	MOVFF	r0x19, r0x17
	CLRF	r0x18
	MOVF	r0x17, W
	ADDLW	0x04
	MOVWF	r0x1b
	MOVLW	0x00
	ADDWFC	r0x18, W
	MOVWF	r0x1c
	CLRF	r0x1d
	MOVF	r0x13, W
	ADDWF	r0x1b, F
	MOVF	r0x14, W
	ADDWFC	r0x1c, F
	MOVF	r0x15, W
	ADDWFC	r0x1d, F
	MOVFF	r0x1b, FSR0L
	MOVFF	r0x1c, PRODL
	MOVF	r0x1d, W
	CALL	__gptrget1
	MOVWF	r0x1b
	MOVF	r0x16, W
; #	MOVWF	r0x1c
; #	MOVF	r0x1b, W
; #	XORWF	r0x1c, W
	MOVWF	r0x1c
	XORWF	r0x1b, W
	BNZ	_00460_DS_
;	.line	398; protocol/hmv_protocol.c	f[HMV_HEADER_SIZE + len + 1u] != (uint8_t)(crc & 0xFFu)) {
	MOVLW	0x05
	ADDWF	r0x17, F
	BTFSC	STATUS, 0
	INCF	r0x18, F
	CLRF	r0x1b
	MOVF	r0x13, W
	ADDWF	r0x17, F
	MOVF	r0x14, W
	ADDWFC	r0x18, F
	MOVF	r0x15, W
	ADDWFC	r0x1b, F
	MOVFF	r0x17, FSR0L
	MOVFF	r0x18, PRODL
	MOVF	r0x1b, W
	CALL	__gptrget1
; #	MOVWF	r0x17
; #	MOVF	r0x17, W
	XORWF	r0x12, W
	BZ	_00461_DS_
_00460_DS_:
;	.line	399; protocol/hmv_protocol.c	p->stats.crc_errors++;
	MOVF	r0x00, W
	ADDLW	0x18
	MOVWF	r0x12
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x16
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x17
	MOVLW	0x04
	ADDWF	r0x12, F
	MOVLW	0x00
	ADDWFC	r0x16, F
	ADDWFC	r0x17, F
	MOVFF	r0x12, FSR0L
	MOVFF	r0x16, PRODL
	MOVF	r0x17, W
	CALL	__gptrget2
	MOVWF	r0x18
	MOVFF	PRODL, r0x1b
	INFSNZ	r0x18, F
	INCF	r0x1b, F
	MOVFF	r0x18, POSTDEC1
	MOVFF	r0x1b, PRODH
	MOVFF	r0x12, FSR0L
	MOVFF	r0x16, PRODL
	MOVF	r0x17, W
	CALL	__gptrput2
;	.line	400; protocol/hmv_protocol.c	drop(p, 1);
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_drop
	MOVLW	0x04
	ADDWF	FSR1L, F
;	.line	401; protocol/hmv_protocol.c	continue;
	BRA	_00451_DS_
_00461_DS_:
;	.line	403; protocol/hmv_protocol.c	if (!hmv_type_known(f[2])) {
	MOVF	r0x13, W
	ADDLW	0x02
	MOVWF	r0x12
	MOVLW	0x00
	ADDWFC	r0x14, W
	MOVWF	r0x16
	MOVLW	0x00
	ADDWFC	r0x15, W
	MOVWF	r0x17
	MOVFF	r0x12, FSR0L
	MOVFF	r0x16, PRODL
	CALL	__gptrget1
; #	MOVWF	r0x18
; #	MOVF	r0x18, W
	MOVWF	POSTDEC1
	CALL	_hmv_type_known
	MOVWF	r0x18
	MOVF	POSTINC1, F
	MOVF	r0x18, W
	BNZ	_00464_DS_
;	.line	405; protocol/hmv_protocol.c	p->stats.unknown_type++;
	MOVF	r0x00, W
	ADDLW	0x18
	MOVWF	r0x18
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x1b
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x1c
	MOVLW	0x0a
	ADDWF	r0x18, F
	MOVLW	0x00
	ADDWFC	r0x1b, F
	ADDWFC	r0x1c, F
	MOVFF	r0x18, FSR0L
	MOVFF	r0x1b, PRODL
	MOVF	r0x1c, W
	CALL	__gptrget2
	MOVWF	r0x1d
	MOVFF	PRODL, r0x1e
	INFSNZ	r0x1d, F
	INCF	r0x1e, F
	MOVFF	r0x1d, POSTDEC1
	MOVFF	r0x1e, PRODH
	MOVFF	r0x18, FSR0L
	MOVFF	r0x1b, PRODL
	MOVF	r0x1c, W
	CALL	__gptrput2
;	.line	406; protocol/hmv_protocol.c	drop(p, total);
	MOVF	r0x1a, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_drop
	MOVLW	0x04
	ADDWF	FSR1L, F
;	.line	407; protocol/hmv_protocol.c	continue;
	BRA	_00451_DS_
_00464_DS_:
;	.line	409; protocol/hmv_protocol.c	if (out != 0) {
	MOVF	r0x03, W
	IORWF	r0x04, W
	IORWF	r0x05, W
	BTFSC	STATUS, 2
	BRA	_00467_DS_
;	.line	410; protocol/hmv_protocol.c	out->type = f[2];
	MOVFF	r0x12, FSR0L
	MOVFF	r0x16, PRODL
	MOVF	r0x17, W
	CALL	__gptrget1
	MOVWF	r0x12
	MOVFF	r0x12, POSTDEC1
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrput1
;	.line	411; protocol/hmv_protocol.c	out->seq = f[3];
	MOVF	r0x03, W
	ADDLW	0x01
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVWF	r0x08
	MOVF	r0x13, W
	ADDLW	0x03
	MOVWF	r0x09
	MOVLW	0x00
	ADDWFC	r0x14, W
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x15, W
	MOVFF	r0x09, FSR0L
	MOVFF	r0x0a, PRODL
	CALL	__gptrget1
	MOVWF	r0x09
	MOVFF	r0x09, POSTDEC1
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, PRODL
	MOVF	r0x08, W
	CALL	__gptrput1
;	.line	412; protocol/hmv_protocol.c	out->len = len;
	MOVF	r0x03, W
	ADDLW	0x02
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x19, POSTDEC1
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, PRODL
	CALL	__gptrput1
;	.line	413; protocol/hmv_protocol.c	for (i = 0; i < len; i++) {
	MOVLW	0x03
	ADDWF	r0x03, F
	MOVLW	0x00
	ADDWFC	r0x04, F
	ADDWFC	r0x05, F
	CLRF	r0x06
_00471_DS_:
	MOVF	r0x19, W
	SUBWF	r0x06, W
	BC	_00467_DS_
;	.line	414; protocol/hmv_protocol.c	out->payload[i] = f[HMV_HEADER_SIZE + i];
	MOVF	r0x06, W
	ADDWF	r0x03, W
	MOVWF	r0x07
	CLRF	WREG
	ADDWFC	r0x04, W
	MOVWF	r0x08
	CLRF	WREG
	ADDWFC	r0x05, W
	MOVWF	r0x09
	MOVFF	r0x06, r0x0a
	CLRF	r0x0b
	MOVLW	0x04
	ADDWF	r0x0a, F
	BTFSC	STATUS, 0
	INCF	r0x0b, F
	CLRF	r0x0c
	MOVF	r0x13, W
	ADDWF	r0x0a, F
	MOVF	r0x14, W
	ADDWFC	r0x0b, F
	MOVF	r0x15, W
	ADDWFC	r0x0c, F
	MOVFF	r0x0a, FSR0L
	MOVFF	r0x0b, PRODL
	MOVF	r0x0c, W
	CALL	__gptrget1
	MOVWF	r0x0a
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	MOVF	r0x09, W
	CALL	__gptrput1
;	.line	413; protocol/hmv_protocol.c	for (i = 0; i < len; i++) {
	INCF	r0x06, F
	BRA	_00471_DS_
_00467_DS_:
;	.line	417; protocol/hmv_protocol.c	p->stats.frames_ok++;
	MOVF	r0x00, W
	ADDLW	0x18
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x05
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	CALL	__gptrget2
	MOVWF	r0x06
	MOVFF	PRODL, r0x07
	INFSNZ	r0x06, F
	INCF	r0x07, F
	MOVFF	r0x06, POSTDEC1
	MOVFF	r0x07, PRODH
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrput2
;	.line	418; protocol/hmv_protocol.c	drop(p, total);
	MOVF	r0x1a, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_drop
	MOVLW	0x04
	ADDWF	FSR1L, F
;	.line	419; protocol/hmv_protocol.c	return 1;
	MOVLW	0x01
_00474_DS_:
;	.line	421; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x1e
	MOVFF	PREINC1, r0x1d
	MOVFF	PREINC1, r0x1c
	MOVFF	PREINC1, r0x1b
	MOVFF	PREINC1, r0x1a
	MOVFF	PREINC1, r0x19
	MOVFF	PREINC1, r0x18
	MOVFF	PREINC1, r0x17
	MOVFF	PREINC1, r0x16
	MOVFF	PREINC1, r0x15
	MOVFF	PREINC1, r0x14
	MOVFF	PREINC1, r0x13
	MOVFF	PREINC1, r0x12
	MOVFF	PREINC1, r0x11
	MOVFF	PREINC1, r0x10
	MOVFF	PREINC1, r0x0f
	MOVFF	PREINC1, r0x0e
	MOVFF	PREINC1, r0x0d
	MOVFF	PREINC1, r0x0c
	MOVFF	PREINC1, r0x0b
	MOVFF	PREINC1, r0x0a
	MOVFF	PREINC1, r0x09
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

; ; Starting pCode block
S_hmv_protocol__hmv_parser_push	code
_hmv_parser_push:
;	.line	345; protocol/hmv_protocol.c	uint8_t hmv_parser_push(hmv_parser_t *p, uint8_t byte)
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
	MOVFF	r0x09, POSTDEC1
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x0b, POSTDEC1
	MOVFF	r0x0c, POSTDEC1
	MOVFF	r0x0d, POSTDEC1
	MOVFF	r0x0e, POSTDEC1
	MOVFF	r0x0f, POSTDEC1
	MOVFF	r0x10, POSTDEC1
	MOVFF	r0x11, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
;	.line	347; protocol/hmv_protocol.c	uint8_t ok = 1;
	MOVLW	0x01
	MOVWF	r0x04
;	.line	349; protocol/hmv_protocol.c	if ((uint8_t)(p->start + p->count) >= HMV_MAX_FRAME) {
	MOVF	r0x00, W
	ADDLW	0x16
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	CALL	__gptrget1
	MOVWF	r0x05
	MOVF	r0x00, W
	ADDLW	0x17
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, PRODL
	CALL	__gptrget1
	MOVWF	r0x06
	MOVF	r0x05, W
	ADDWF	r0x06, F
	MOVLW	0x16
	SUBWF	r0x06, W
	BTFSS	STATUS, 0
	BRA	_00421_DS_
;	.line	350; protocol/hmv_protocol.c	if (p->start == 0u) {
	MOVF	r0x05, W
	BNZ	_00430_DS_
;	.line	352; protocol/hmv_protocol.c	p->stats.overflows++;
	MOVF	r0x00, W
	ADDLW	0x18
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x07
	MOVLW	0x0c
	ADDWF	r0x05, F
	MOVLW	0x00
	ADDWFC	r0x06, F
	ADDWFC	r0x07, F
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrget2
	MOVWF	r0x08
	MOVFF	PRODL, r0x09
	INFSNZ	r0x08, F
	INCF	r0x09, F
	MOVFF	r0x08, POSTDEC1
	MOVFF	r0x09, PRODH
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrput2
;	.line	353; protocol/hmv_protocol.c	ok = 0;
	CLRF	r0x04
;	.line	354; protocol/hmv_protocol.c	drop(p, 1);
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_drop
	MOVLW	0x04
	ADDWF	FSR1L, F
_00430_DS_:
;	.line	357; protocol/hmv_protocol.c	for (i = 0; i < p->count; i++) {
	MOVF	r0x00, W
	ADDLW	0x16
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x07
	MOVF	r0x00, W
	ADDLW	0x17
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x09
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x0a
	CLRF	r0x0b
_00423_DS_:
	MOVFF	r0x08, FSR0L
	MOVFF	r0x09, PRODL
	MOVF	r0x0a, W
	CALL	__gptrget1
; #	MOVWF	r0x0c
; #	MOVF	r0x0c, W
	SUBWF	r0x0b, W
	BC	_00419_DS_
;	.line	358; protocol/hmv_protocol.c	p->buf[i] = p->buf[(uint8_t)(p->start + i)];
	MOVF	r0x0b, W
	ADDWF	r0x00, W
	MOVWF	r0x0c
	CLRF	WREG
	ADDWFC	r0x01, W
	MOVWF	r0x0d
	CLRF	WREG
	ADDWFC	r0x02, W
	MOVWF	r0x0e
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrget1
	MOVWF	r0x0f
	MOVF	r0x0b, W
	ADDWF	r0x0f, F
	CLRF	r0x10
	CLRF	r0x11
	MOVF	r0x00, W
	ADDWF	r0x0f, F
	MOVF	r0x01, W
	ADDWFC	r0x10, F
	MOVF	r0x02, W
	ADDWFC	r0x11, F
	MOVFF	r0x0f, FSR0L
	MOVFF	r0x10, PRODL
	MOVF	r0x11, W
	CALL	__gptrget1
	MOVWF	r0x0f
	MOVFF	r0x0f, POSTDEC1
	MOVFF	r0x0c, FSR0L
	MOVFF	r0x0d, PRODL
	MOVF	r0x0e, W
	CALL	__gptrput1
;	.line	357; protocol/hmv_protocol.c	for (i = 0; i < p->count; i++) {
	INCF	r0x0b, F
	BRA	_00423_DS_
_00419_DS_:
;	.line	360; protocol/hmv_protocol.c	p->start = 0;
	CLRF	POSTDEC1
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrput1
_00421_DS_:
;	.line	362; protocol/hmv_protocol.c	p->buf[(uint8_t)(p->start + p->count)] = byte;
	MOVF	r0x00, W
	ADDLW	0x16
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	CALL	__gptrget1
	MOVWF	r0x05
	MOVF	r0x00, W
	ADDLW	0x17
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x08
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, PRODL
	CALL	__gptrget1
; #	MOVWF	r0x09
; #	MOVF	r0x09, W
	ADDWF	r0x05, F
	MOVF	r0x05, W
	ADDWF	r0x00, F
	CLRF	WREG
	ADDWFC	r0x01, F
	CLRF	WREG
	ADDWFC	r0x02, F
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
;	.line	363; protocol/hmv_protocol.c	p->count++;
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, PRODL
	MOVF	r0x08, W
	CALL	__gptrget1
	MOVWF	r0x00
	INCF	r0x00, F
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, PRODL
	MOVF	r0x08, W
	CALL	__gptrput1
;	.line	364; protocol/hmv_protocol.c	return ok;
	MOVF	r0x04, W
;	.line	365; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x11
	MOVFF	PREINC1, r0x10
	MOVFF	PREINC1, r0x0f
	MOVFF	PREINC1, r0x0e
	MOVFF	PREINC1, r0x0d
	MOVFF	PREINC1, r0x0c
	MOVFF	PREINC1, r0x0b
	MOVFF	PREINC1, r0x0a
	MOVFF	PREINC1, r0x09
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

; ; Starting pCode block
S_hmv_protocol__drop	code
_drop:
;	.line	333; protocol/hmv_protocol.c	static void drop(hmv_parser_t *p, uint8_t n)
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
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
;	.line	335; protocol/hmv_protocol.c	if (n > p->count) {
	MOVF	r0x00, W
	ADDLW	0x17
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x06
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, PRODL
	CALL	__gptrget1
	MOVWF	r0x07
	MOVF	r0x03, W
; #	SUBWF	r0x07, W
; #	BTFSC	STATUS, 0
; #	GOTO	_00399_DS_
; #	MOVFF	r0x07, r0x03
; #	MOVLW	0x16
;	.line	336; protocol/hmv_protocol.c	n = p->count;
	SUBWF	r0x07, W
;	.line	338; protocol/hmv_protocol.c	p->start = (uint8_t)(p->start + n);
	BTFSS	STATUS, 0
	MOVFF	r0x07, r0x03
	MOVLW	0x16
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
	MOVWF	r0x07
	MOVF	r0x03, W
	ADDWF	r0x07, F
	MOVFF	r0x07, POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
;	.line	339; protocol/hmv_protocol.c	p->count = (uint8_t)(p->count - n);
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, PRODL
	MOVF	r0x06, W
	CALL	__gptrget1
	MOVWF	r0x07
	MOVF	r0x03, W
	SUBWF	r0x07, W
	MOVWF	r0x03
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, PRODL
	MOVF	r0x06, W
	CALL	__gptrput1
;	.line	340; protocol/hmv_protocol.c	if (p->count == 0u) {
	MOVF	r0x03, W
	BNZ	_00402_DS_
;	.line	341; protocol/hmv_protocol.c	p->start = 0;
	CLRF	POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
_00402_DS_:
;	.line	343; protocol/hmv_protocol.c	}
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

; ; Starting pCode block
S_hmv_protocol__hmv_parser_init	code
_hmv_parser_init:
;	.line	324; protocol/hmv_protocol.c	void hmv_parser_init(hmv_parser_t *p)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
;	.line	327; protocol/hmv_protocol.c	uint8_t *s = (uint8_t *)p;
	MOVFF	PLUSW2, r0x02
; #	MOVF	r0x02, W
; #	MOVWF	r0x02
; #	MOVF	r0x02, W
; #	MOVF	r0x01, W
; #	MOVF	r0x01, W
; #	MOVWF	r0x01
; #	MOVF	r0x01, W
; #	MOVF	r0x00, W
; #	MOVF	r0x00, W
; #	MOVWF	r0x00
;	.line	328; protocol/hmv_protocol.c	for (i = 0; i < (uint8_t)sizeof(hmv_parser_t); i++) {
	CLRF	r0x03
_00384_DS_:
;	.line	329; protocol/hmv_protocol.c	s[i] = 0;
	MOVF	r0x03, W
	ADDWF	r0x00, W
	MOVWF	r0x04
	CLRF	WREG
	ADDWFC	r0x01, W
	MOVWF	r0x05
	CLRF	WREG
	ADDWFC	r0x02, W
	CLRF	POSTDEC1
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, PRODL
	CALL	__gptrput1
;	.line	328; protocol/hmv_protocol.c	for (i = 0; i < (uint8_t)sizeof(hmv_parser_t); i++) {
	INCF	r0x03, F
	MOVLW	0x26
	SUBWF	r0x03, W
	BNC	_00384_DS_
;	.line	331; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_decode_set_timeout	code
_hmv_decode_set_timeout:
;	.line	249; protocol/hmv_protocol.c	uint8_t hmv_decode_set_timeout(const hmv_frame_t *f, uint16_t *timeout_ms)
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
;	.line	251; protocol/hmv_protocol.c	uint8_t r = check_frame(f, HMV_MSG_SET_TIMEOUT, HMV_LEN_SET_TIMEOUT);
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVLW	0x06
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_check_frame
	MOVWF	r0x06
	MOVLW	0x05
	ADDWF	FSR1L, F
	MOVFF	r0x06, r0x07
;	.line	252; protocol/hmv_protocol.c	if (r == HMV_ERR_NONE && timeout_ms != 0) {
	MOVF	r0x06, W
	BNZ	_00376_DS_
	MOVF	r0x03, W
	IORWF	r0x04, W
	IORWF	r0x05, W
	BZ	_00376_DS_
;	.line	253; protocol/hmv_protocol.c	*timeout_ms = hmv_get_u16(f->payload);
	MOVLW	0x03
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_get_u16
	MOVWF	r0x00
	MOVFF	PRODL, r0x01
	MOVLW	0x03
	ADDWF	FSR1L, F
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, PRODH
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrput2
_00376_DS_:
;	.line	255; protocol/hmv_protocol.c	return r;
	MOVF	r0x07, W
;	.line	256; protocol/hmv_protocol.c	}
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

; ; Starting pCode block
S_hmv_protocol__hmv_decode_servo_power	code
_hmv_decode_servo_power:
;	.line	240; protocol/hmv_protocol.c	uint8_t hmv_decode_servo_power(const hmv_frame_t *f, uint8_t *on)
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
;	.line	242; protocol/hmv_protocol.c	uint8_t r = check_frame(f, HMV_MSG_SERVO_POWER, HMV_LEN_SERVO_POWER);
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVLW	0x05
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_check_frame
	MOVWF	r0x06
	MOVLW	0x05
	ADDWF	FSR1L, F
	MOVFF	r0x06, r0x07
;	.line	243; protocol/hmv_protocol.c	if (r == HMV_ERR_NONE && on != 0) {
	MOVF	r0x06, W
	BNZ	_00368_DS_
	MOVF	r0x03, W
	IORWF	r0x04, W
	IORWF	r0x05, W
	BZ	_00368_DS_
;	.line	244; protocol/hmv_protocol.c	*on = f->payload[0];
	MOVLW	0x03
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
	MOVWF	r0x00
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrput1
_00368_DS_:
;	.line	246; protocol/hmv_protocol.c	return r;
	MOVF	r0x07, W
;	.line	247; protocol/hmv_protocol.c	}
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

; ; Starting pCode block
S_hmv_protocol__hmv_decode_set_speed	code
_hmv_decode_set_speed:
;	.line	230; protocol/hmv_protocol.c	uint8_t hmv_decode_set_speed(const hmv_frame_t *f, hmv_speed_t *out)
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
;	.line	232; protocol/hmv_protocol.c	uint8_t r = check_frame(f, HMV_MSG_SET_SPEED, HMV_LEN_SET_SPEED);
	MOVLW	0x04
	MOVWF	POSTDEC1
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_check_frame
	MOVWF	r0x06
	MOVLW	0x05
	ADDWF	FSR1L, F
	MOVFF	r0x06, r0x07
;	.line	233; protocol/hmv_protocol.c	if (r == HMV_ERR_NONE && out != 0) {
	MOVF	r0x06, W
	BTFSS	STATUS, 2
	BRA	_00360_DS_
	MOVF	r0x03, W
	IORWF	r0x04, W
	IORWF	r0x05, W
	BTFSC	STATUS, 2
	BRA	_00360_DS_
;	.line	234; protocol/hmv_protocol.c	out->left = (int16_t)hmv_get_u16(&f->payload[0]);
	MOVLW	0x03
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_get_u16
	MOVWF	r0x06
	MOVFF	PRODL, r0x08
	MOVLW	0x03
	ADDWF	FSR1L, F
	MOVFF	r0x06, POSTDEC1
	MOVFF	r0x08, PRODH
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrput2
;	.line	235; protocol/hmv_protocol.c	out->right = (int16_t)hmv_get_u16(&f->payload[2]);
	MOVLW	0x02
	ADDWF	r0x03, F
	MOVLW	0x00
	ADDWFC	r0x04, F
	ADDWFC	r0x05, F
	MOVLW	0x02
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_get_u16
	MOVWF	r0x00
	MOVFF	PRODL, r0x01
	MOVLW	0x03
	ADDWF	FSR1L, F
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, PRODH
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrput2
_00360_DS_:
;	.line	237; protocol/hmv_protocol.c	return r;
	MOVF	r0x07, W
;	.line	238; protocol/hmv_protocol.c	}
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

; ; Starting pCode block
S_hmv_protocol__check_frame	code
_check_frame:
;	.line	222; protocol/hmv_protocol.c	static uint8_t check_frame(const hmv_frame_t *f, uint8_t type, uint8_t len)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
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
;	.line	224; protocol/hmv_protocol.c	if (f == 0 || f->type != type || f->len != len) {
	MOVF	r0x00, W
	IORWF	r0x01, W
	IORWF	r0x02, W
	BZ	_00337_DS_
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
; #	MOVWF	r0x05
; #	MOVF	r0x05, W
	XORWF	r0x03, W
	BNZ	_00337_DS_
	MOVLW	0x02
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
; #	MOVWF	r0x00
; #	MOVF	r0x00, W
	XORWF	r0x04, W
	BZ	_00338_DS_
_00337_DS_:
;	.line	225; protocol/hmv_protocol.c	return HMV_ERR_BAD_LENGTH;
	MOVLW	0x01
	BRA	_00341_DS_
_00338_DS_:
;	.line	227; protocol/hmv_protocol.c	return HMV_ERR_NONE;
	CLRF	WREG
_00341_DS_:
;	.line	228; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_encode_error	code
_hmv_encode_error:
;	.line	213; protocol/hmv_protocol.c	uint8_t hmv_encode_error(uint8_t *buf, uint8_t cap, uint8_t seq, uint8_t code, uint8_t request_type)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x06, POSTDEC1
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
;	.line	216; protocol/hmv_protocol.c	p[0] = code;
	MOVF	r0x05, W
	BANKSEL	_hmv_encode_error_p_65536_74
	MOVWF	_hmv_encode_error_p_65536_74, B
;	.line	217; protocol/hmv_protocol.c	p[1] = request_type;
	MOVF	r0x06, W
; removed redundant BANKSEL
	MOVWF	(_hmv_encode_error_p_65536_74 + 1), B
;	.line	218; protocol/hmv_protocol.c	return hmv_encode(buf, cap, HMV_MSG_ERROR, seq, p, HMV_LEN_ERROR);
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_hmv_encode_error_p_65536_74)
	MOVWF	POSTDEC1
	MOVLW	LOW(_hmv_encode_error_p_65536_74)
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	SETF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode
	MOVWF	r0x00
	MOVLW	0x0a
	ADDWF	FSR1L, F
	MOVF	r0x00, W
;	.line	219; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x06
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_encode_status	code
_hmv_encode_status:
;	.line	195; protocol/hmv_protocol.c	uint8_t hmv_encode_status(uint8_t *buf, uint8_t cap, uint8_t seq, const hmv_status_t *s)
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
	MOVFF	r0x09, POSTDEC1
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x0b, POSTDEC1
	MOVFF	r0x0c, POSTDEC1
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
	MOVLW	0x09
	MOVFF	PLUSW2, r0x07
;	.line	198; protocol/hmv_protocol.c	if (s == 0) {
	MOVF	r0x05, W
	IORWF	r0x06, W
	IORWF	r0x07, W
	BNZ	_00326_DS_
;	.line	199; protocol/hmv_protocol.c	return 0;
	CLRF	WREG
	BRA	_00327_DS_
_00326_DS_:
;	.line	201; protocol/hmv_protocol.c	p[0] = s->flags;
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrget1
; #	MOVWF	r0x08
; #	MOVF	r0x08, W
	BANKSEL	_hmv_encode_status_p_65536_71
	MOVWF	_hmv_encode_status_p_65536_71, B
;	.line	202; protocol/hmv_protocol.c	p[1] = s->reset_cause;
	MOVF	r0x05, W
	ADDLW	0x01
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x09
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x08, FSR0L
	MOVFF	r0x09, PRODL
	CALL	__gptrget1
; #	MOVWF	r0x08
; #	MOVF	r0x08, W
	BANKSEL	(_hmv_encode_status_p_65536_71 + 1)
	MOVWF	(_hmv_encode_status_p_65536_71 + 1), B
;	.line	203; protocol/hmv_protocol.c	hmv_put_u16(&p[2], s->timeout_ms);
	MOVLW	HIGH(_hmv_encode_status_p_65536_71 + 2)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_status_p_65536_71 + 2)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVF	r0x05, W
	ADDLW	0x02
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x0c
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x0b, FSR0L
	MOVFF	r0x0c, PRODL
	CALL	__gptrget2
	MOVWF	r0x0b
	MOVFF	PRODL, r0x0c
	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u16
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	204; protocol/hmv_protocol.c	hmv_put_u16(&p[4], (uint16_t)s->speed_left);
	MOVLW	HIGH(_hmv_encode_status_p_65536_71 + 4)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_status_p_65536_71 + 4)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVF	r0x05, W
	ADDLW	0x04
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x0c
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x0b, FSR0L
	MOVFF	r0x0c, PRODL
	CALL	__gptrget2
	MOVWF	r0x0b
	MOVFF	PRODL, r0x0c
	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u16
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	205; protocol/hmv_protocol.c	hmv_put_u16(&p[6], (uint16_t)s->speed_right);
	MOVLW	HIGH(_hmv_encode_status_p_65536_71 + 6)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_status_p_65536_71 + 6)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVF	r0x05, W
	ADDLW	0x06
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x0c
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x0b, FSR0L
	MOVFF	r0x0c, PRODL
	CALL	__gptrget2
	MOVWF	r0x0b
	MOVFF	PRODL, r0x0c
	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u16
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	206; protocol/hmv_protocol.c	hmv_put_u16(&p[8], s->frames_ok);
	MOVLW	HIGH(_hmv_encode_status_p_65536_71 + 8)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_status_p_65536_71 + 8)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVF	r0x05, W
	ADDLW	0x08
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x0c
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x0b, FSR0L
	MOVFF	r0x0c, PRODL
	CALL	__gptrget2
	MOVWF	r0x0b
	MOVFF	PRODL, r0x0c
	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u16
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	207; protocol/hmv_protocol.c	hmv_put_u16(&p[10], s->frames_bad);
	MOVLW	HIGH(_hmv_encode_status_p_65536_71 + 10)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_status_p_65536_71 + 10)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVF	r0x05, W
	ADDLW	0x0a
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x0c
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x0b, FSR0L
	MOVFF	r0x0c, PRODL
	CALL	__gptrget2
	MOVWF	r0x0b
	MOVFF	PRODL, r0x0c
	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u16
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	208; protocol/hmv_protocol.c	hmv_put_u16(&p[12], s->frames_unknown);
	MOVLW	HIGH(_hmv_encode_status_p_65536_71 + 12)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_status_p_65536_71 + 12)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVF	r0x05, W
	ADDLW	0x0c
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x0c
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x0b, FSR0L
	MOVFF	r0x0c, PRODL
	CALL	__gptrget2
	MOVWF	r0x0b
	MOVFF	PRODL, r0x0c
	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u16
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	209; protocol/hmv_protocol.c	hmv_put_u16(&p[14], s->timeouts);
	MOVLW	HIGH(_hmv_encode_status_p_65536_71 + 14)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_status_p_65536_71 + 14)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVLW	0x0e
	ADDWF	r0x05, F
	MOVLW	0x00
	ADDWFC	r0x06, F
	ADDWFC	r0x07, F
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrget2
	MOVWF	r0x05
	MOVFF	PRODL, r0x06
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u16
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	210; protocol/hmv_protocol.c	return hmv_encode(buf, cap, HMV_MSG_STATUS, seq, p, HMV_LEN_STATUS);
	MOVLW	0x10
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_hmv_encode_status_p_65536_71)
	MOVWF	POSTDEC1
	MOVLW	LOW(_hmv_encode_status_p_65536_71)
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVLW	0x83
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode
	MOVWF	r0x00
	MOVLW	0x0a
	ADDWF	FSR1L, F
	MOVF	r0x00, W
_00327_DS_:
;	.line	211; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x0c
	MOVFF	PREINC1, r0x0b
	MOVFF	PREINC1, r0x0a
	MOVFF	PREINC1, r0x09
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

; ; Starting pCode block
S_hmv_protocol__hmv_encode_encoders	code
_hmv_encode_encoders:
;	.line	183; protocol/hmv_protocol.c	uint8_t hmv_encode_encoders(uint8_t *buf, uint8_t cap, uint8_t seq, const hmv_encoders_t *e)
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
	MOVFF	r0x09, POSTDEC1
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x0b, POSTDEC1
	MOVFF	r0x0c, POSTDEC1
	MOVFF	r0x0d, POSTDEC1
	MOVFF	r0x0e, POSTDEC1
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
	MOVLW	0x09
	MOVFF	PLUSW2, r0x07
;	.line	186; protocol/hmv_protocol.c	if (e == 0) {
	MOVF	r0x05, W
	IORWF	r0x06, W
	IORWF	r0x07, W
	BNZ	_00319_DS_
;	.line	187; protocol/hmv_protocol.c	return 0;
	CLRF	WREG
	BRA	_00320_DS_
_00319_DS_:
;	.line	189; protocol/hmv_protocol.c	hmv_put_u32(&p[0], (uint32_t)e->left);
	MOVLW	HIGH(_hmv_encode_encoders_p_65536_68)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_encoders_p_65536_68)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrget4
	MOVWF	r0x0b
	MOVFF	PRODL, r0x0c
	MOVFF	PRODH, r0x0d
	MOVFF	FSR0L, r0x0e
	MOVF	r0x0e, W
	MOVWF	POSTDEC1
	MOVF	r0x0d, W
	MOVWF	POSTDEC1
	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u32
	MOVLW	0x07
	ADDWF	FSR1L, F
;	.line	190; protocol/hmv_protocol.c	hmv_put_u32(&p[4], (uint32_t)e->right);
	MOVLW	HIGH(_hmv_encode_encoders_p_65536_68 + 4)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_encoders_p_65536_68 + 4)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVF	r0x05, W
	ADDLW	0x04
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x0c
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x0b, FSR0L
	MOVFF	r0x0c, PRODL
	CALL	__gptrget4
	MOVWF	r0x0b
	MOVFF	PRODL, r0x0c
	MOVFF	PRODH, r0x0d
	MOVFF	FSR0L, r0x0e
	MOVF	r0x0e, W
	MOVWF	POSTDEC1
	MOVF	r0x0d, W
	MOVWF	POSTDEC1
	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u32
	MOVLW	0x07
	ADDWF	FSR1L, F
;	.line	191; protocol/hmv_protocol.c	hmv_put_u32(&p[8], e->timestamp_us);
	MOVLW	HIGH(_hmv_encode_encoders_p_65536_68 + 8)
	MOVWF	r0x09
	MOVLW	LOW(_hmv_encode_encoders_p_65536_68 + 8)
	MOVWF	r0x08
	MOVLW	0x80
	MOVWF	r0x0a
	MOVLW	0x08
	ADDWF	r0x05, F
	MOVLW	0x00
	ADDWFC	r0x06, F
	ADDWFC	r0x07, F
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrget4
	MOVWF	r0x05
	MOVFF	PRODL, r0x06
	MOVFF	PRODH, r0x07
	MOVFF	FSR0L, r0x0b
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	_hmv_put_u32
	MOVLW	0x07
	ADDWF	FSR1L, F
;	.line	192; protocol/hmv_protocol.c	return hmv_encode(buf, cap, HMV_MSG_ENCODERS, seq, p, HMV_LEN_ENCODERS);
	MOVLW	0x0c
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_hmv_encode_encoders_p_65536_68)
	MOVWF	POSTDEC1
	MOVLW	LOW(_hmv_encode_encoders_p_65536_68)
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVLW	0x82
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode
	MOVWF	r0x00
	MOVLW	0x0a
	ADDWF	FSR1L, F
	MOVF	r0x00, W
_00320_DS_:
;	.line	193; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x0e
	MOVFF	PREINC1, r0x0d
	MOVFF	PREINC1, r0x0c
	MOVFF	PREINC1, r0x0b
	MOVFF	PREINC1, r0x0a
	MOVFF	PREINC1, r0x09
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

; ; Starting pCode block
S_hmv_protocol__hmv_encode_version	code
_hmv_encode_version:
;	.line	170; protocol/hmv_protocol.c	uint8_t hmv_encode_version(uint8_t *buf, uint8_t cap, uint8_t seq, const hmv_version_t *v)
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
	MOVFF	r0x09, POSTDEC1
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
	MOVLW	0x09
	MOVFF	PLUSW2, r0x07
;	.line	173; protocol/hmv_protocol.c	if (v == 0) {
	MOVF	r0x05, W
	IORWF	r0x06, W
	IORWF	r0x07, W
	BNZ	_00312_DS_
;	.line	174; protocol/hmv_protocol.c	return 0;
	CLRF	WREG
	BRA	_00313_DS_
_00312_DS_:
;	.line	176; protocol/hmv_protocol.c	p[0] = v->protocol;
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrget1
; #	MOVWF	r0x08
; #	MOVF	r0x08, W
	BANKSEL	_hmv_encode_version_p_65536_65
	MOVWF	_hmv_encode_version_p_65536_65, B
;	.line	177; protocol/hmv_protocol.c	p[1] = v->fw_major;
	MOVF	r0x05, W
	ADDLW	0x01
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x09
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x08, FSR0L
	MOVFF	r0x09, PRODL
	CALL	__gptrget1
; #	MOVWF	r0x08
; #	MOVF	r0x08, W
	BANKSEL	(_hmv_encode_version_p_65536_65 + 1)
	MOVWF	(_hmv_encode_version_p_65536_65 + 1), B
;	.line	178; protocol/hmv_protocol.c	p[2] = v->fw_minor;
	MOVF	r0x05, W
	ADDLW	0x02
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x06, W
	MOVWF	r0x09
	MOVLW	0x00
	ADDWFC	r0x07, W
	MOVFF	r0x08, FSR0L
	MOVFF	r0x09, PRODL
	CALL	__gptrget1
; #	MOVWF	r0x08
; #	MOVF	r0x08, W
	BANKSEL	(_hmv_encode_version_p_65536_65 + 2)
	MOVWF	(_hmv_encode_version_p_65536_65 + 2), B
;	.line	179; protocol/hmv_protocol.c	p[3] = v->transports;
	MOVLW	0x03
	ADDWF	r0x05, F
	MOVLW	0x00
	ADDWFC	r0x06, F
	ADDWFC	r0x07, F
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrget1
; #	MOVWF	r0x05
; #	MOVF	r0x05, W
	BANKSEL	(_hmv_encode_version_p_65536_65 + 3)
	MOVWF	(_hmv_encode_version_p_65536_65 + 3), B
;	.line	180; protocol/hmv_protocol.c	return hmv_encode(buf, cap, HMV_MSG_VERSION, seq, p, HMV_LEN_VERSION);
	MOVLW	0x04
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_hmv_encode_version_p_65536_65)
	MOVWF	POSTDEC1
	MOVLW	LOW(_hmv_encode_version_p_65536_65)
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVLW	0x81
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode
	MOVWF	r0x00
	MOVLW	0x0a
	ADDWF	FSR1L, F
	MOVF	r0x00, W
_00313_DS_:
;	.line	181; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x09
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

; ; Starting pCode block
S_hmv_protocol__hmv_encode_ack	code
_hmv_encode_ack:
;	.line	163; protocol/hmv_protocol.c	uint8_t hmv_encode_ack(uint8_t *buf, uint8_t cap, uint8_t seq, uint8_t acked_type)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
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
;	.line	166; protocol/hmv_protocol.c	p[0] = acked_type;
	MOVF	r0x05, W
	BANKSEL	_hmv_encode_ack_p_65536_63
	MOVWF	_hmv_encode_ack_p_65536_63, B
;	.line	167; protocol/hmv_protocol.c	return hmv_encode(buf, cap, HMV_MSG_ACK, seq, p, HMV_LEN_ACK);
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_hmv_encode_ack_p_65536_63)
	MOVWF	POSTDEC1
	MOVLW	LOW(_hmv_encode_ack_p_65536_63)
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode
	MOVWF	r0x00
	MOVLW	0x0a
	ADDWF	FSR1L, F
	MOVF	r0x00, W
;	.line	168; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_encode	code
_hmv_encode:
;	.line	84; protocol/hmv_protocol.c	uint8_t hmv_encode(uint8_t *buf, uint8_t cap, uint8_t type, uint8_t seq,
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
	MOVFF	r0x09, POSTDEC1
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x0b, POSTDEC1
	MOVFF	r0x0c, POSTDEC1
	MOVFF	r0x0d, POSTDEC1
	MOVFF	r0x0e, POSTDEC1
	MOVFF	r0x0f, POSTDEC1
	MOVFF	r0x10, POSTDEC1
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
	MOVLW	0x09
	MOVFF	PLUSW2, r0x07
	MOVLW	0x0a
	MOVFF	PLUSW2, r0x08
	MOVLW	0x0b
	MOVFF	PLUSW2, r0x09
;	.line	91; protocol/hmv_protocol.c	if (buf == 0 || len > HMV_MAX_PAYLOAD || (len > 0u && payload == 0)) {
	MOVF	r0x00, W
	IORWF	r0x01, W
	IORWF	r0x02, W
	BZ	_00261_DS_
	MOVLW	0x11
	SUBWF	r0x09, W
	BC	_00261_DS_
	MOVF	r0x09, W
	BZ	_00262_DS_
	MOVF	r0x06, W
	IORWF	r0x07, W
	IORWF	r0x08, W
	BNZ	_00262_DS_
_00261_DS_:
;	.line	92; protocol/hmv_protocol.c	return 0;
	CLRF	WREG
	BRA	_00272_DS_
_00262_DS_:
;	.line	94; protocol/hmv_protocol.c	n = HMV_FRAME_SIZE(len);
	MOVLW	0x06
	ADDWF	r0x09, W
; #	MOVWF	r0x0a
; #	MOVF	r0x0a, W
;	.line	95; protocol/hmv_protocol.c	if (cap < n) {
	MOVWF	r0x0a
	SUBWF	r0x03, W
	BC	_00267_DS_
;	.line	96; protocol/hmv_protocol.c	return 0;
	CLRF	WREG
	BRA	_00272_DS_
_00267_DS_:
;	.line	98; protocol/hmv_protocol.c	buf[0] = HMV_SOF;
	MOVLW	0xa5
	MOVWF	POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
;	.line	99; protocol/hmv_protocol.c	buf[1] = len;
	MOVF	r0x00, W
	ADDLW	0x01
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x0c
	MOVFF	r0x09, POSTDEC1
	MOVFF	r0x03, FSR0L
	MOVFF	r0x0b, PRODL
	CALL	__gptrput1
;	.line	100; protocol/hmv_protocol.c	buf[2] = type;
	MOVF	r0x00, W
	ADDLW	0x02
	MOVWF	r0x0d
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x0e
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x0d, FSR0L
	MOVFF	r0x0e, PRODL
	CALL	__gptrput1
;	.line	101; protocol/hmv_protocol.c	buf[3] = seq;
	MOVF	r0x00, W
	ADDLW	0x03
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x0d
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x04, FSR0L
	MOVFF	r0x0d, PRODL
	CALL	__gptrput1
;	.line	102; protocol/hmv_protocol.c	for (i = 0; i < len; i++) {
	CLRF	r0x04
_00270_DS_:
	MOVF	r0x09, W
	SUBWF	r0x04, W
	BC	_00268_DS_
;	.line	103; protocol/hmv_protocol.c	buf[HMV_HEADER_SIZE + i] = payload[i];
	MOVFF	r0x04, r0x05
	CLRF	r0x0d
	MOVLW	0x04
	ADDWF	r0x05, F
	BTFSC	STATUS, 0
	INCF	r0x0d, F
	CLRF	r0x0e
	MOVF	r0x00, W
	ADDWF	r0x05, F
	MOVF	r0x01, W
	ADDWFC	r0x0d, F
	MOVF	r0x02, W
	ADDWFC	r0x0e, F
	MOVF	r0x04, W
	ADDWF	r0x06, W
	MOVWF	r0x0f
	CLRF	WREG
	ADDWFC	r0x07, W
	MOVWF	r0x10
	CLRF	WREG
	ADDWFC	r0x08, W
	MOVFF	r0x0f, FSR0L
	MOVFF	r0x10, PRODL
	CALL	__gptrget1
	MOVWF	r0x0f
	MOVFF	r0x0f, POSTDEC1
	MOVFF	r0x05, FSR0L
	MOVFF	r0x0d, PRODL
	MOVF	r0x0e, W
	CALL	__gptrput1
;	.line	102; protocol/hmv_protocol.c	for (i = 0; i < len; i++) {
	INCF	r0x04, F
	BRA	_00270_DS_
_00268_DS_:
;	.line	105; protocol/hmv_protocol.c	crc = hmv_crc16(&buf[1], (uint8_t)(len + 3u));
	MOVLW	0x03
	ADDWF	r0x09, W
; #	MOVWF	r0x04
; #	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_hmv_crc16
	MOVWF	r0x03
	MOVFF	PRODL, r0x04
	MOVLW	0x04
	ADDWF	FSR1L, F
;	.line	106; protocol/hmv_protocol.c	buf[HMV_HEADER_SIZE + len] = (uint8_t)(crc >> 8);
	CLRF	r0x05
	MOVF	r0x09, W
	ADDLW	0x04
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVWF	r0x07
	CLRF	r0x08
	MOVF	r0x00, W
	ADDWF	r0x06, F
	MOVF	r0x01, W
	ADDWFC	r0x07, F
	MOVF	r0x02, W
	ADDWFC	r0x08, F
	MOVF	r0x04, W
	MOVWF	r0x0b
	MOVFF	r0x0b, POSTDEC1
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, PRODL
	MOVF	r0x08, W
	CALL	__gptrput1
;	.line	107; protocol/hmv_protocol.c	buf[HMV_HEADER_SIZE + len + 1u] = (uint8_t)(crc & 0xFFu);
	MOVLW	0x05
	ADDWF	r0x09, F
	BTFSC	STATUS, 0
	INCF	r0x05, F
	MOVF	r0x09, W
	ADDWF	r0x00, F
	MOVF	r0x05, W
	ADDWFC	r0x01, F
	CLRF	WREG
	ADDWFC	r0x02, F
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
;	.line	108; protocol/hmv_protocol.c	return n;
	MOVF	r0x0a, W
_00272_DS_:
;	.line	109; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x10
	MOVFF	PREINC1, r0x0f
	MOVFF	PREINC1, r0x0e
	MOVFF	PREINC1, r0x0d
	MOVFF	PREINC1, r0x0c
	MOVFF	PREINC1, r0x0b
	MOVFF	PREINC1, r0x0a
	MOVFF	PREINC1, r0x09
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

; ; Starting pCode block
S_hmv_protocol__hmv_type_known	code
_hmv_type_known:
;	.line	78; protocol/hmv_protocol.c	uint8_t hmv_type_known(uint8_t type)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
;	.line	80; protocol/hmv_protocol.c	return (uint8_t)(hmv_type_payload_len(type) != 0xFFu);
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_type_payload_len
	MOVWF	r0x00
	MOVF	POSTINC1, F
	MOVF	r0x00, W
	XORLW	0xff
	BNZ	_00255_DS_
	CLRF	r0x00
	INCF	r0x00, F
	BRA	_00256_DS_
_00255_DS_:
	CLRF	r0x00
_00256_DS_:
	MOVF	r0x00, W
	BSF	STATUS, 0
	TSTFSZ	WREG
	BCF	STATUS, 0
	CLRF	r0x00
	RLCF	r0x00, F
	MOVF	r0x00, W
;	.line	81; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_type_payload_len	code
_hmv_type_payload_len:
;	.line	58; protocol/hmv_protocol.c	uint8_t hmv_type_payload_len(uint8_t type)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
;	.line	60; protocol/hmv_protocol.c	switch (type) {
	MOVF	r0x00, W
	XORLW	0x01
	BZ	_00154_DS_
	MOVF	r0x00, W
	XORLW	0x02
	BZ	_00155_DS_
	MOVF	r0x00, W
	XORLW	0x03
	BZ	_00156_DS_
	MOVF	r0x00, W
	XORLW	0x04
	BZ	_00157_DS_
	MOVF	r0x00, W
	XORLW	0x05
	BZ	_00158_DS_
	MOVF	r0x00, W
	XORLW	0x06
	BZ	_00159_DS_
	MOVF	r0x00, W
	XORLW	0x07
	BZ	_00160_DS_
	MOVF	r0x00, W
	XORLW	0x08
	BZ	_00161_DS_
	MOVF	r0x00, W
	XORLW	0x80
	BZ	_00162_DS_
	MOVF	r0x00, W
	XORLW	0x81
	BZ	_00163_DS_
	MOVF	r0x00, W
	XORLW	0x82
	BZ	_00164_DS_
	MOVF	r0x00, W
	XORLW	0x83
	BZ	_00165_DS_
	MOVF	r0x00, W
	XORLW	0xff
	BZ	_00166_DS_
	BRA	_00167_DS_
_00154_DS_:
;	.line	61; protocol/hmv_protocol.c	case HMV_MSG_PING: return HMV_LEN_PING;
	CLRF	WREG
	BRA	_00169_DS_
_00155_DS_:
;	.line	62; protocol/hmv_protocol.c	case HMV_MSG_SET_SPEED: return HMV_LEN_SET_SPEED;
	MOVLW	0x04
	BRA	_00169_DS_
_00156_DS_:
;	.line	63; protocol/hmv_protocol.c	case HMV_MSG_GET_ENCODERS: return HMV_LEN_GET_ENCODERS;
	CLRF	WREG
	BRA	_00169_DS_
_00157_DS_:
;	.line	64; protocol/hmv_protocol.c	case HMV_MSG_STOP: return HMV_LEN_STOP;
	CLRF	WREG
	BRA	_00169_DS_
_00158_DS_:
;	.line	65; protocol/hmv_protocol.c	case HMV_MSG_SERVO_POWER: return HMV_LEN_SERVO_POWER;
	MOVLW	0x01
	BRA	_00169_DS_
_00159_DS_:
;	.line	66; protocol/hmv_protocol.c	case HMV_MSG_SET_TIMEOUT: return HMV_LEN_SET_TIMEOUT;
	MOVLW	0x02
	BRA	_00169_DS_
_00160_DS_:
;	.line	67; protocol/hmv_protocol.c	case HMV_MSG_GET_STATUS: return HMV_LEN_GET_STATUS;
	CLRF	WREG
	BRA	_00169_DS_
_00161_DS_:
;	.line	68; protocol/hmv_protocol.c	case HMV_MSG_RESET_ENCODERS: return HMV_LEN_RESET_ENCODERS;
	CLRF	WREG
	BRA	_00169_DS_
_00162_DS_:
;	.line	69; protocol/hmv_protocol.c	case HMV_MSG_ACK: return HMV_LEN_ACK;
	MOVLW	0x01
	BRA	_00169_DS_
_00163_DS_:
;	.line	70; protocol/hmv_protocol.c	case HMV_MSG_VERSION: return HMV_LEN_VERSION;
	MOVLW	0x04
	BRA	_00169_DS_
_00164_DS_:
;	.line	71; protocol/hmv_protocol.c	case HMV_MSG_ENCODERS: return HMV_LEN_ENCODERS;
	MOVLW	0x0c
	BRA	_00169_DS_
_00165_DS_:
;	.line	72; protocol/hmv_protocol.c	case HMV_MSG_STATUS: return HMV_LEN_STATUS;
	MOVLW	0x10
	BRA	_00169_DS_
_00166_DS_:
;	.line	73; protocol/hmv_protocol.c	case HMV_MSG_ERROR: return HMV_LEN_ERROR;
	MOVLW	0x02
	BRA	_00169_DS_
_00167_DS_:
;	.line	74; protocol/hmv_protocol.c	default: return 0xFFu;
	SETF	WREG
_00169_DS_:
;	.line	76; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_crc16	code
_hmv_crc16:
;	.line	47; protocol/hmv_protocol.c	uint16_t hmv_crc16(const uint8_t *data, uint8_t len)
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
;	.line	49; protocol/hmv_protocol.c	uint16_t crc = HMV_CRC_INIT;
	SETF	r0x04
	SETF	r0x05
;	.line	51; protocol/hmv_protocol.c	for (i = 0; i < len; i++) {
	CLRF	r0x06
_00136_DS_:
	MOVF	r0x03, W
	SUBWF	r0x06, W
	BC	_00134_DS_
;	.line	52; protocol/hmv_protocol.c	crc = hmv_crc16_update(crc, data[i]);
	MOVF	r0x06, W
	ADDWF	r0x00, W
	MOVWF	r0x07
	CLRF	WREG
	ADDWFC	r0x01, W
	MOVWF	r0x08
	CLRF	WREG
	ADDWFC	r0x02, W
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	CALL	__gptrget1
; #	MOVWF	r0x07
; #	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	CALL	_hmv_crc16_update
	MOVWF	r0x04
	MOVFF	PRODL, r0x05
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	51; protocol/hmv_protocol.c	for (i = 0; i < len; i++) {
	INCF	r0x06, F
	BRA	_00136_DS_
_00134_DS_:
;	.line	54; protocol/hmv_protocol.c	return crc;
	MOVFF	r0x05, PRODL
	MOVF	r0x04, W
;	.line	55; protocol/hmv_protocol.c	}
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

; ; Starting pCode block
S_hmv_protocol__hmv_crc16_update	code
_hmv_crc16_update:
;	.line	39; protocol/hmv_protocol.c	uint16_t hmv_crc16_update(uint16_t crc, uint8_t byte)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
;	.line	41; protocol/hmv_protocol.c	uint8_t x = (uint8_t)((crc >> 8) ^ byte);
	MOVF	r0x01, W
	XORWF	r0x02, F
;	.line	42; protocol/hmv_protocol.c	x ^= (uint8_t)(x >> 4);
	SWAPF	r0x02, W
	ANDLW	0x0f
	MOVWF	r0x03
	MOVF	r0x02, W
	XORWF	r0x03, F
;	.line	43; protocol/hmv_protocol.c	crc = (uint16_t)((crc << 8) ^ ((uint16_t)x << 12) ^ ((uint16_t)x << 5) ^ (uint16_t)x);
	MOVF	r0x00, W
	MOVWF	r0x04
	CLRF	r0x02
	CLRF	r0x05
	SWAPF	r0x03, W
	ANDLW	0xf0
	MOVWF	r0x01
	CLRF	r0x00
	MOVF	r0x00, W
	XORWF	r0x02, F
	MOVF	r0x01, W
	XORWF	r0x04, F
	SWAPF	r0x05, W
	ANDLW	0xf0
	MOVWF	r0x01
	SWAPF	r0x03, W
	MOVWF	r0x00
	ANDLW	0x0f
	XORWF	r0x00, F
	ADDWF	r0x01, F
	RLCF	r0x00, F
	RLCF	r0x01, F
	MOVF	r0x00, W
	XORWF	r0x02, F
	MOVF	r0x01, W
	XORWF	r0x04, F
	MOVF	r0x02, W
	XORWF	r0x03, F
	MOVF	r0x04, W
	XORWF	r0x05, F
;	.line	44; protocol/hmv_protocol.c	return crc;
	MOVFF	r0x05, PRODL
	MOVF	r0x03, W
;	.line	45; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_get_u32	code
_hmv_get_u32:
;	.line	30; protocol/hmv_protocol.c	uint32_t hmv_get_u32(const uint8_t *p)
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
	MOVFF	r0x0b, POSTDEC1
	MOVFF	r0x0c, POSTDEC1
	MOVFF	r0x0d, POSTDEC1
	MOVFF	r0x0e, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
;	.line	32; protocol/hmv_protocol.c	return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
	MOVWF	r0x03
	CLRF	r0x04
	CLRF	r0x05
	CLRF	r0x06
	MOVF	r0x00, W
	ADDLW	0x01
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	CALL	__gptrget1
	CLRF	r0x0d
	MOVWF	r0x0c
	CLRF	r0x0b
	MOVF	r0x0b, W
	IORWF	r0x03, F
	MOVF	r0x0c, W
	IORWF	r0x04, F
	MOVF	r0x0d, W
	IORWF	r0x05, F
	IORWF	r0x06, F
	MOVF	r0x00, W
	ADDLW	0x02
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	CALL	__gptrget1
	CLRF	r0x0e
	MOVWF	r0x0d
	CLRF	r0x0b
	MOVF	r0x0b, W
	IORWF	r0x03, F
	IORWF	r0x04, F
	MOVF	r0x0d, W
	IORWF	r0x05, F
	MOVF	r0x0e, W
	IORWF	r0x06, F
	MOVLW	0x03
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
	MOVWF	r0x0b
	CLRF	r0x08
	MOVF	r0x08, W
	IORWF	r0x03, F
	IORWF	r0x04, F
	IORWF	r0x05, F
	MOVF	r0x0b, W
	IORWF	r0x06, F
	MOVFF	r0x06, FSR0L
	MOVFF	r0x05, PRODH
	MOVFF	r0x04, PRODL
	MOVF	r0x03, W
;	.line	33; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x0e
	MOVFF	PREINC1, r0x0d
	MOVFF	PREINC1, r0x0c
	MOVFF	PREINC1, r0x0b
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

; ; Starting pCode block
S_hmv_protocol__hmv_get_u16	code
_hmv_get_u16:
;	.line	25; protocol/hmv_protocol.c	uint16_t hmv_get_u16(const uint8_t *p)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
;	.line	27; protocol/hmv_protocol.c	return (uint16_t)((uint16_t)p[0] | ((uint16_t)p[1] << 8));
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
	MOVWF	r0x03
	CLRF	r0x04
	INCF	r0x00, F
	BNC	_00119_DS_
	INFSNZ	r0x01, F
	INCF	r0x02, F
_00119_DS_:
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
	MOVWF	r0x05
	CLRF	r0x02
	MOVF	r0x02, W
	IORWF	r0x03, F
	MOVF	r0x05, W
	IORWF	r0x04, F
	MOVFF	r0x04, PRODL
	MOVF	r0x03, W
;	.line	28; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_hmv_protocol__hmv_put_u32	code
_hmv_put_u32:
;	.line	17; protocol/hmv_protocol.c	void hmv_put_u32(uint8_t *p, uint32_t v)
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
	MOVFF	r0x09, POSTDEC1
	MOVFF	r0x0a, POSTDEC1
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
;	.line	19; protocol/hmv_protocol.c	p[0] = (uint8_t)(v & 0xFFu);
	MOVF	r0x03, W
	MOVWF	r0x07
	MOVFF	r0x07, POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
;	.line	20; protocol/hmv_protocol.c	p[1] = (uint8_t)((v >> 8) & 0xFFu);
	MOVF	r0x00, W
	ADDLW	0x01
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x09
; #	MOVF	r0x04, W
; #	MOVWF	r0x0b
; #	MOVF	r0x0b, W
	MOVF	r0x04, W
	MOVWF	r0x0a
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	MOVF	r0x09, W
	CALL	__gptrput1
;	.line	21; protocol/hmv_protocol.c	p[2] = (uint8_t)((v >> 16) & 0xFFu);
	MOVF	r0x00, W
	ADDLW	0x02
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x09
	MOVF	r0x05, W
	MOVWF	r0x0a
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	MOVF	r0x09, W
	CALL	__gptrput1
;	.line	22; protocol/hmv_protocol.c	p[3] = (uint8_t)(v >> 24);
	MOVLW	0x03
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVF	r0x06, W
	MOVWF	r0x03
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
;	.line	23; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x0a
	MOVFF	PREINC1, r0x09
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

; ; Starting pCode block
S_hmv_protocol__hmv_put_u16	code
_hmv_put_u16:
;	.line	11; protocol/hmv_protocol.c	void hmv_put_u16(uint8_t *p, uint16_t v)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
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
;	.line	13; protocol/hmv_protocol.c	p[0] = (uint8_t)(v & 0xFFu);
	MOVF	r0x03, W
	MOVWF	r0x05
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
;	.line	14; protocol/hmv_protocol.c	p[1] = (uint8_t)(v >> 8);
	INCF	r0x00, F
	BNC	_00107_DS_
	INFSNZ	r0x01, F
	INCF	r0x02, F
_00107_DS_:
	MOVF	r0x04, W
	MOVWF	r0x03
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
;	.line	15; protocol/hmv_protocol.c	}
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	



; Statistics:
; code size:	 8070 (0x1f86) bytes ( 6.16%)
;           	 4035 (0x0fc3) words
; udata size:	   35 (0x0023) bytes ( 1.95%)
; access size:	   31 (0x001f) bytes


	end
