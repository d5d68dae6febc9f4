#!/usr/bin/env python3
"""imu-sim decode and send against a board on a pseudo-terminal (the live tests of `ctest -R
imu_sim.live`).

usage: live_check.py IMU_SIM PROTOCOL_DATA_DIR WORK_DIR CASE
CASE: latency | commands | send | interrupt | status_line

The board here is a pty master that behaves as the firmware does on its UART: it boots in text
mode and streams samples made by the real encoder (`imu-sim replay --uart-out` of a generated
run, one line or frame every 10 ms), answers command lines in its current mode ("mode binary"
switches to binary frames and is answered by a binary message frame, "mode text" back), and
answers anything else with "# error: unknown command". Exit status 0 when the case holds.
"""
import os
import select
import signal
import subprocess
import sys
import threading
import time
import tty

IMU_SIM, DATA, WORK, CASE = sys.argv[1:5]


def fail(why):
    sys.exit('live_check %s: %s' % (CASE, why))


def streams():
    """Text lines and binary frames of 2 s of generated motion, from the firmware encoder."""
    os.makedirs(WORK, exist_ok=True)
    run = os.path.join(WORK, 'run.csv')
    subprocess.run([IMU_SIM, 'gen', '--scenario', 'smooth', '--duration', '4', '--rest', '1',
                    '--seed', '3', '-o', run], check=True, capture_output=True)
    out = {}
    for mode in ('text', 'binary'):
        uart = os.path.join(WORK, 'uart.' + mode)
        subprocess.run([IMU_SIM, 'replay', run, '--mode', mode, '--uart-out', uart, '-o',
                        os.path.join(WORK, 'est.csv')], check=True, capture_output=True)
        data = open(uart, 'rb').read()
        if mode == 'text':
            units = [l + b'\r\n' for l in data.split(b'\r\n') if l and not l.startswith(b'#')]
        else:
            # sample frames only (30 bytes on the wire with the delimiter, docs/protocol.md);
            # the replay's own messages (its boot line) are left out
            units = [f + b'\x00' for f in data.split(b'\x00') if len(f) == 29]
        out[mode] = units
    return out


class Board(threading.Thread):
    def __init__(self, units, period_s=0.01, autostream=True):
        super().__init__(daemon=True)
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)  # raw before any byte arrives; kept open so no write is lost
        self.path = os.ttyname(self.slave)
        self.units = units
        self.period = period_s
        self.mode = 'text'
        self.streaming = autostream
        self.commands = []
        self.stop = False
        self.lock = threading.Lock()
        self.sent_at = []  # (time, mode, index) of each sample unit written

    def write(self, data):
        with self.lock:
            os.write(self.master, data)

    def reply(self, text):
        if self.mode == 'text':
            self.write(b'# ' + text.encode() + b'\r\n')
        else:
            self.write(open(os.path.join(DATA, 'message_ok.bin'), 'rb').read())  # "ok"

    def run(self):
        self.write(b'# mpu6050-attitude (test board) text mode\r\n')
        pending = b''
        index = 0
        next_t = time.monotonic()
        while not self.stop:
            r, _, _ = select.select([self.master], [], [], 0.002)
            if r:
                try:
                    pending += os.read(self.master, 256)
                except OSError:
                    return
                while b'\n' in pending:
                    line, pending = pending.split(b'\n', 1)
                    cmd = line.strip(b'\r').decode()
                    self.commands.append(cmd)
                    if cmd == 'mode binary':
                        self.mode = 'binary'
                        self.reply('ok: mode binary')
                    elif cmd == 'mode text':
                        self.mode = 'text'
                        self.reply('ok: mode text')
                    elif cmd == 'status':
                        self.reply('status: filter robust, mode ' + self.mode)
                    else:
                        self.reply('error: unknown command')
            if self.streaming and time.monotonic() >= next_t:
                units = self.units[self.mode]
                self.write(units[index % len(units)])
                self.sent_at.append((time.monotonic(), self.mode, index))
                index += 1
                next_t += self.period


def decode(board, *args, stderr=subprocess.PIPE):
    return subprocess.Popen([IMU_SIM, 'decode', board.path, '--baud', '921600'] + list(args),
                            stdout=subprocess.PIPE, stderr=stderr)


def case_latency(units):
    """Rows reach a pipe within 100 ms of their bytes, in text and in binary."""
    for mode in ('text', 'binary'):
        board = Board(units, autostream=False)
        board.mode = mode
        board.start()
        p = decode(board, '-o', '-', '--quiet', '--seconds', '30')
        fd = p.stdout.fileno()
        got = b''
        worst = 0.0
        for k in range(40):
            unit = units[mode][k]
            sent = time.monotonic()
            board.write(unit)
            lines_before = got.count(b'\n')
            deadline = sent + 2.0
            while got.count(b'\n') < lines_before + (2 if k == 0 else 1):  # header first
                r, _, _ = select.select([fd], [], [], max(0.0, deadline - time.monotonic()))
                if not r:
                    fail('%s: row %d did not appear within 2 s' % (mode, k))
                got += os.read(fd, 4096)
            worst = max(worst, time.monotonic() - sent)
            time.sleep(0.005)
        p.send_signal(signal.SIGINT)
        p.communicate(timeout=10)
        board.stop = True
        if worst > 0.1:
            fail('%s: a row appeared %.1f ms after its bytes (limit 100 ms)' % (mode, worst * 1e3))
        print('%s: 40 rows, worst latency %.1f ms' % (mode, worst * 1e3))
        if not got.startswith(b't_s,qw,qx,qy,qz,seq,flags\n'):
            fail('no CSV header: %r' % got[:60])


def case_commands(units):
    """decode --command switches the board to binary first, then decodes the binary stream."""
    board = Board(units)
    board.start()
    out = os.path.join(WORK, 'commands.csv')
    p = decode(board, '--command', 'mode binary', '--command', 'status', '--count', '50',
               '--seconds', '20', '-o', out)
    stdout, stderr = (s.decode() for s in p.communicate(timeout=30))
    board.stop = True
    if p.returncode != 0:
        fail('exit %d\n%s\n%s' % (p.returncode, stdout, stderr))
    if board.commands[:2] != ['mode binary', 'status']:
        fail('the board received %r' % board.commands)
    for want in ('device: ok', 'device: mpu6050-attitude (test board) text mode'):
        if want not in stderr:
            fail('stderr lacks %r:\n%s' % (want, stderr))
    if '(binary, serial 921600 baud)' not in stdout or 'frames:            50' not in stdout:
        fail('summary:\n' + stdout)
    rows = open(out).read().splitlines()
    if len(rows) != 51:
        fail('%d rows, expected 50' % (len(rows) - 1))
    print('mode switched by command, 50 binary rows decoded')


def case_send(units):
    """send prints each command and the board's replies; a refused command gives exit 1."""
    board = Board(units)
    board.start()
    p = subprocess.run([IMU_SIM, 'send', board.path, 'status', 'mode text'],
                       capture_output=True, text=True, timeout=30)
    if p.returncode != 0:
        fail('exit %d\n%s\n%s' % (p.returncode, p.stdout, p.stderr))
    # Messages the board sent meanwhile (its boot line) are printed too, before the reply.
    status_at = p.stdout.find('status: filter robust, mode text\n> mode text\nok: mode text\n')
    if not p.stdout.startswith('> status\n') or status_at < 0:
        fail('output:\n' + p.stdout)
    p = subprocess.run([IMU_SIM, 'send', board.path, 'frobnicate'], capture_output=True,
                       text=True, timeout=30)
    board.stop = True
    if p.returncode != 1 or 'error: unknown command' not in p.stdout:
        fail('a refused command: exit %d\n%s\n%s' % (p.returncode, p.stdout, p.stderr))
    silent = Board(units, autostream=False)
    os.close(silent.master)  # nobody answers: the wait is bounded by --timeout
    t = time.monotonic()
    p = subprocess.run([IMU_SIM, 'send', silent.path, 'status', '--timeout', '0.3'],
                       capture_output=True, text=True, timeout=30)
    if p.returncode != 1 or time.monotonic() - t > 5:
        fail('no board: exit %d after %.1f s\n%s' % (p.returncode, time.monotonic() - t,
                                                      p.stderr))
    print('send: replies printed, refusal and silence give exit 1')


def case_interrupt(units):
    """Ctrl-C ends a live decode with every row kept and the summary printed."""
    board = Board(units)
    board.start()
    out = os.path.join(WORK, 'interrupted.csv')
    p = decode(board, '-o', out)
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    stdout, stderr = (s.decode() for s in p.communicate(timeout=10))
    board.stop = True
    if p.returncode != 0 or 'stopped:           interrupted' not in stdout:
        fail('exit %d\n%s\n%s' % (p.returncode, stdout, stderr))
    rows = len(open(out).read().splitlines()) - 1
    frames = int(stdout.split('frames:')[1].split()[0])
    if rows != frames or rows < 50:
        fail('%d rows kept, %d frames decoded' % (rows, frames))
    print('interrupted after %d rows, all kept' % rows)


def case_status_line(units):
    """On a terminal, one status line on stderr, refreshed at most twice a second."""
    board = Board(units)
    board.start()
    term_master, term_slave = os.openpty()
    p = decode(board, '-o', os.path.join(WORK, 'status.csv'), '--seconds', '2.2',
               stderr=term_slave)
    os.close(term_slave)
    seen = b''
    while True:
        try:
            r, _, _ = select.select([term_master], [], [], 5)
            if not r:
                break
            chunk = os.read(term_master, 4096)
        except OSError:
            break
        if not chunk:
            break
        seen += chunk
    p.wait(timeout=10)
    board.stop = True
    updates = seen.count(b'rows/s')
    if p.returncode != 0 or not 1 <= updates <= 5 or b'crc errors 0' not in seen:
        fail('exit %d, %d status updates in 2.2 s:\n%r' % (p.returncode, updates, seen))
    q = subprocess.Popen([IMU_SIM, 'decode', board.path, '-o', os.devnull, '--seconds', '1',
                          '--quiet'], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    print('%d status updates in 2.2 s' % updates)
    q.communicate(timeout=10)


units = streams()
{'latency': case_latency, 'commands': case_commands, 'send': case_send,
 'interrupt': case_interrupt, 'status_line': case_status_line}[CASE](units)
