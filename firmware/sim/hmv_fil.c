/* hmv_fil.c - firmware-in-the-loop bench: the robot base's hardware-
 * independent firmware (request handling, servo timing maths, encoder
 * counting, command timeout, wire protocol) compiled for the host and served
 * on a pseudo-terminal, with a model of the two servo wheels and their
 * single-channel encoders driven by the commanded pulse widths.
 *
 * Host drivers talk to the pty exactly as to the board's serial port.
 *
 *   hmv_fil [options]
 *     --speedup X         simulated seconds per wall-clock second (default 1)
 *     --ppr N             encoder pulses per wheel turn (4)
 *     --wheel-radius M    wheel radius [m], for the log (0.035)
 *     --max-rpm R         wheel speed at full command [rev/min] (50)
 *     --deadband-us U     |pulse - 1500| below which the wheel stands (20)
 *     --saturation-us U   |pulse - 1500| at which full speed is reached (200)
 *     --tau-ms T          first-order lag of the wheel speed [ms] (60)
 *     --link PATH         also create a symlink PATH -> the pty
 *     --path-file FILE    also write the pty path to FILE
 *     --log FILE          CSV log of the wheel state ('-' for stderr)
 *     --log-period-ms N   log period in simulated ms (100)
 *     --stay              keep running when the peer closes the pty
 *
 * Prints the pty path as the first line on stdout. Runs until SIGINT/SIGTERM
 * or until the peer, having opened the pty, closes it again. */
#define _XOPEN_SOURCE 600
#define _DEFAULT_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include "app.h"
#include "board.h"
#include "encoder.h"
#include "fw_config.h"
#include "hmv_protocol.h"

typedef struct {
    double speedup;
    int ppr;
    double wheel_radius; /* [m] */
    double max_rpm;      /* [rev/min] */
    double deadband_us;  /* [us] */
    double sat_us;       /* [us] */
    double tau_ms;       /* [ms] */
    const char *link;
    const char *path_file;
    const char *log;
    double log_period_ms;
    int stay;
} fil_params_t;

typedef struct {
    double pulse_us; /* [us] commanded pulse width */
    double rps;      /* [rev/s] wheel speed, + = robot forward */
    double travel;   /* [rev] total distance turned, either way */
    long emitted;    /* encoder pulses generated */
    int mirrored;    /* servo mounted mirrored */
} wheel_t;

static fil_params_t P = {1.0, 4, 0.035, 50.0, 20.0, 200.0, 60.0, NULL, NULL, NULL, 100.0, 0};
static wheel_t wl = {1500, 0, 0, 0, 0}, wr = {1500, 0, 0, 0, 1};
static int servo_on;
static uint64_t sim_us;
static int master = -1;
static volatile sig_atomic_t stop_flag;
static volatile sig_atomic_t reset_flag;

/* ---- board.h for the bench ---------------------------------------------- */
void board_servo_power(uint8_t on) { servo_on = on; }
void board_set_pulses_us(uint16_t l, uint16_t r)
{
    wl.pulse_us = l;
    wr.pulse_us = r;
}
void board_read_encoders(hmv_encoders_t *out)
{
    out->left = enc_left.count;
    out->right = enc_right.count;
    out->timestamp_us = (uint32_t)sim_us;
}
void board_reset_encoders(void)
{
    enc_reset(&enc_left);
    enc_reset(&enc_right);
}
uint8_t board_usb_configured(void) { return 0; }
uint32_t board_now(void) { return (uint32_t)(sim_us * 3u); }
/* The wheel model takes a new pulse width at once: the next pulse is now. */
uint32_t board_next_pulse(uint8_t wheel)
{
    (void)wheel;
    return board_now();
}
/* The next pulse is now, and moves with every simulated millisecond. */
uint8_t board_pulse_epoch(void) { return (uint8_t)(sim_us / 1000u); }
uint16_t board_rx_overflows(uint8_t link)
{
    (void)link;
    return 0; /* the pty holds what the bench has not read */
}
static uint16_t boot_id;
uint16_t board_boot_id(void) { return boot_id; }

/* ---- wheel and encoder model -------------------------------------------- */
static double target_rps(const wheel_t *w)
{
    double off = w->pulse_us - SERVO_NEUTRAL_US;
    double a = fabs(off);
    if (!servo_on || a <= P.deadband_us) return 0.0;
    double frac = (a - P.deadband_us) / (P.sat_us - P.deadband_us);
    if (frac > 1.0) frac = 1.0;
    double s = (off > 0 ? 1.0 : -1.0) * (w->mirrored ? -1.0 : 1.0);
    return s * frac * P.max_rpm / 60.0;
}

static void wheel_step(wheel_t *w, enc_chan_t *e, double dt)
{
    double tgt = target_rps(w);
    if (P.tau_ms > 0) {
        double k = dt / (P.tau_ms * 1e-3);
        if (k > 1.0) k = 1.0;
        w->rps += (tgt - w->rps) * k;
    } else {
        w->rps = tgt;
    }
    w->travel += fabs(w->rps) * dt;
    long due = (long)floor(w->travel * P.ppr);
    while (w->emitted < due) { /* the hall switch gives no direction */
        ENC_PULSE(*e);
        w->emitted++;
    }
}

/* ---- boot ------------------------------------------------------------------ */
/* A new boot identifier at every start of the firmware (a start of the bench,
 * or a reset by SIGUSR1), the firmware's state at its reset values. */
static void boot(app_link_t *link, uint8_t cause)
{
    uint16_t previous = boot_id;
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    do {
        boot_id = (uint16_t)(((uint32_t)ts.tv_nsec ^ (uint32_t)ts.tv_sec ^ ((uint32_t)getpid() << 7)) & 0xFFFFu);
        FILE *ur = fopen("/dev/urandom", "rb");
        if (ur) {
            uint16_t r;
            if (fread(&r, sizeof r, 1, ur) == 1) boot_id ^= r;
            fclose(ur);
        }
        ts.tv_nsec++;
    } while (boot_id == previous);
    sim_us = 0; /* the base's clock restarts */
    app_init(cause, HMV_TRANSPORT_UART);
    app_link_init(link, 0);
}

/* ---- pty ------------------------------------------------------------------ */
static void on_signal(int s)
{
    (void)s;
    stop_flag = 1;
}

/* SIGUSR1: the base resets (as at a brown-out): the firmware starts again on
 * the same pty with a new boot identifier, counters at 0, servo power off. */
static void on_reset(int s)
{
    (void)s;
    reset_flag = 1;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

void board_link_send(uint8_t id, const uint8_t HMV_NEAR *d, uint8_t n)
{
    (void)id;
    while (n > 0) {
        ssize_t w = write(master, d, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            if (errno == EAGAIN) {
                struct pollfd pf = {master, POLLOUT, 0};
                poll(&pf, 1, 10);
                continue;
            }
            return; /* peer gone */
        }
        d += w;
        n = (uint8_t)(n - w);
    }
}

static int arg_is(const char *a, const char *name) { return strcmp(a, name) == 0; }

static void usage(void)
{
    fprintf(stderr, "usage: hmv_fil [--speedup X] [--ppr N] [--wheel-radius M] [--max-rpm R]\n"
                    "               [--deadband-us U] [--saturation-us U] [--tau-ms T] [--link PATH]\n"
                    "               [--path-file FILE] [--log FILE|-] [--log-period-ms N] [--stay]\n");
}

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (arg_is(a, "--stay")) {
            P.stay = 1;
            continue;
        }
        if (arg_is(a, "-h") || arg_is(a, "--help")) {
            usage();
            return 0;
        }
        if (!v) {
            usage();
            return 2;
        }
        if (arg_is(a, "--speedup"))
            P.speedup = atof(v);
        else if (arg_is(a, "--ppr"))
            P.ppr = atoi(v);
        else if (arg_is(a, "--wheel-radius"))
            P.wheel_radius = atof(v);
        else if (arg_is(a, "--max-rpm"))
            P.max_rpm = atof(v);
        else if (arg_is(a, "--deadband-us"))
            P.deadband_us = atof(v);
        else if (arg_is(a, "--saturation-us"))
            P.sat_us = atof(v);
        else if (arg_is(a, "--tau-ms"))
            P.tau_ms = atof(v);
        else if (arg_is(a, "--link"))
            P.link = v;
        else if (arg_is(a, "--path-file"))
            P.path_file = v;
        else if (arg_is(a, "--log"))
            P.log = v;
        else if (arg_is(a, "--log-period-ms"))
            P.log_period_ms = atof(v);
        else {
            usage();
            return 2;
        }
        i++;
    }
    if (P.speedup <= 0 || P.ppr <= 0 || P.sat_us <= P.deadband_us || P.log_period_ms <= 0) {
        fprintf(stderr, "hmv_fil: invalid parameter (speedup > 0, ppr > 0, saturation-us > deadband-us)\n");
        return 2;
    }

    master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
        perror("hmv_fil: posix_openpt");
        return 1;
    }
    const char *path = ptsname(master);
    if (!path) {
        perror("hmv_fil: ptsname");
        return 1;
    }
    char slave_path[256];
    snprintf(slave_path, sizeof slave_path, "%s", path);
    /* Raw mode on the terminal, so a client that does not set up termios
     * still gets the bytes unchanged. */
    int s = open(slave_path, O_RDWR | O_NOCTTY);
    if (s >= 0) {
        struct termios t;
        if (tcgetattr(s, &t) == 0) {
            cfmakeraw(&t);
            cfsetispeed(&t, B115200);
            cfsetospeed(&t, B115200);
            tcsetattr(s, TCSANOW, &t);
        }
        close(s);
    }
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    if (P.link) {
        unlink(P.link);
        if (symlink(slave_path, P.link) != 0) perror("hmv_fil: symlink");
    }
    if (P.path_file) {
        FILE *pf = fopen(P.path_file, "w");
        if (pf) {
            fprintf(pf, "%s\n", slave_path);
            fclose(pf);
        }
    }
    printf("%s\n", slave_path);
    fflush(stdout);

    FILE *log = NULL;
    if (P.log) {
        log = arg_is(P.log, "-") ? stderr : fopen(P.log, "w");
        if (log) {
            fprintf(log, "t_s,servo_power,left_pulse_us,right_pulse_us,left_rps,right_rps,"
                         "left_m_s,right_m_s,enc_left,enc_right\n");
        }
    }

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sa.sa_handler = on_reset;
    sigaction(SIGUSR1, &sa, NULL);
    signal(SIGPIPE, SIG_IGN);

    app_link_t link;
    boot(&link, HMV_RESET_POWER_ON);

    const uint64_t step_us = 1000;            /* model step: 1 ms simulated */
    uint64_t next_log = 0;
    int connected = 0;
    double t0 = now_s();
    uint8_t rx[256];   /* bytes read, handled once the clock has caught up */
    ssize_t rx_n = 0;

    while (!stop_flag) {
        if (reset_flag) {
            reset_flag = 0;
            boot(&link, HMV_RESET_MCLR);
            t0 = now_s();
            next_log = 0;
        }
        /* Simulated time that should have elapsed by now. */
        uint64_t target = (uint64_t)((now_s() - t0) * P.speedup * 1e6);
        while (sim_us + step_us <= target) {
            sim_us += step_us;
            wheel_step(&wl, &enc_left, step_us * 1e-6);
            wheel_step(&wr, &enc_right, step_us * 1e-6);
            app_poll();
            if (rx_n == 0) app_link_idle(&link); /* bytes read meanwhile ended the silence */
            if (log && sim_us >= next_log) {
                next_log += (uint64_t)(P.log_period_ms * 1000.0);
                double c = 2.0 * M_PI * P.wheel_radius;
                fprintf(log, "%.3f,%d,%.0f,%.0f,%.4f,%.4f,%.4f,%.4f,%ld,%ld\n", sim_us * 1e-6, servo_on,
                        wl.pulse_us, wr.pulse_us, wl.rps, wr.rps, wl.rps * c, wr.rps * c,
                        (long)enc_left.count, (long)enc_right.count);
                fflush(log);
            }
        }
        /* Bytes just read are handled at the time they were read, not at the
         * time of the previous catch-up (the process may have been descheduled
         * in between on a busy machine). */
        if (rx_n > 0) {
            app_link_heard(&link, board_now());
            for (ssize_t i = 0; i < rx_n; i++) app_link_rx(&link, rx[i]);
            rx_n = 0;
        }

        /* Wait for bytes until the next simulated millisecond is due. */
        double wait_ms = ((double)(sim_us + step_us) / (P.speedup * 1e6) - (now_s() - t0)) * 1e3;
        int timeout = wait_ms > 0 ? (int)ceil(wait_ms) : 0;
        if (timeout > 20) timeout = 20;
        struct pollfd pf = {master, POLLIN, 0};
        int r = poll(&pf, 1, timeout);
        if (r < 0) {
            if (errno == EINTR) continue;
            break;
        }
        if (pf.revents & POLLHUP) {
            /* No process has the terminal open. */
            if (connected && !P.stay) break;
            if (!(pf.revents & POLLIN)) {
                struct timespec ts = {0, 2000000};
                nanosleep(&ts, NULL);
                continue;
            }
        } else {
            connected = 1;
        }
        if (pf.revents & POLLIN) {
            ssize_t n = read(master, rx, sizeof rx);
            if (n > 0) {
                rx_n = n;
            } else if (n < 0 && errno == EIO) {
                if (connected && !P.stay) break;
            }
        }
    }
    if (P.link) unlink(P.link);
    if (log && log != stderr) fclose(log);
    close(master);
    return 0;
}
