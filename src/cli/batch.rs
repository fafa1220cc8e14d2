//! `quadplan plan --jsonl`: one JSON mission per input line, one JSON answer per output line,
//! in input order, planned on every core.
//!
//! A reader thread reads the input into blocks of lines (one buffer each) and queues them,
//! a block as soon as the input has nothing more waiting; the main thread takes what is
//! queued (up to [`CHUNK`] lines), answers it on all cores and writes the answers in order.
//! When nothing more is waiting it flushes, so an interactive caller that writes one line and
//! waits gets its answer at once, while a large batch is planned in parallel and written in
//! large blocks. Memory stays bounded: at most [`QUEUE`] blocks wait, each of at most
//! [`BLOCK_LINES`] lines and [`BLOCK_BYTES`] bytes past its last line, each line at most
//! [`MAX_LINE`] bytes.

use std::fmt::Write as _;
use std::io::{self, BufRead, BufReader, BufWriter, Read, Write};
use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{self, Receiver, TryRecvError};
use std::sync::Mutex;

use serde::Serialize;

use super::plan::route_error_parts;
use super::summary::{string, write_json, PlanSummary};
use super::EXIT_BAD_INPUT;
use crate::mission_file::{self, FastJson};
use crate::trajectory::Trajectory;

/// Lines answered together (split across the cores).
pub const CHUNK: usize = 4096;
/// Lines of one block of the reader at most.
pub const BLOCK_LINES: usize = 512;
/// A block is sent once its lines hold this many bytes.
pub const BLOCK_BYTES: usize = 1 << 18;
/// Blocks read ahead at most.
pub const QUEUE: usize = 16;
/// The longest mission line accepted, bytes (without its newline): a mission's limit. A
/// longer line is answered with an `"input"` error and skipped.
pub const MAX_LINE: usize = mission_file::MAX_MISSION_BYTES;

/// Lines read together: their bytes, one after the other, and per line its 1-based number
/// and its range in `text`, or its length if it was too long.
#[derive(Default)]
struct Block {
    text: Vec<u8>,
    lines: Vec<(u64, Result<Range<usize>, usize>)>,
}

/// One input line: its 1-based number and its bytes, or that it was too long.
struct Line<'a> {
    number: u64,
    text: Result<&'a [u8], usize>,
}

/// Answers every non-empty line of `input` on `output`, on all cores.
pub fn batch<R: Read + Send, W: Write>(input: R, output: W) -> io::Result<()> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    batch_with(input, output, threads)
}

/// [`batch`] on `threads` threads (1: all on the calling thread).
pub fn batch_with<R: Read + Send, W: Write>(input: R, output: W, threads: usize) -> io::Result<()> {
    let mut out = BufWriter::with_capacity(1 << 16, output);
    let (tx, rx) = mpsc::sync_channel::<io::Result<Block>>(QUEUE);
    std::thread::scope(|scope| {
        scope.spawn(move || read_blocks(input, |block| tx.send(block).is_ok()));
        let result = answer_all(&rx, &mut out, threads.max(1));
        // Dropping the receiver ends the reader at its next block.
        drop(rx);
        result
    })?;
    out.flush()
}

/// The reader: every line (without its newline) into blocks, each given to `send` when full
/// or when the input has nothing more waiting, until the input ends or `send` refuses.
fn read_blocks<R: Read>(input: R, mut send: impl FnMut(io::Result<Block>) -> bool) {
    let mut input = BufReader::with_capacity(1 << 16, input);
    let mut number = 0u64;
    let mut block = Block::default();
    loop {
        let start = block.text.len();
        let read = (&mut input)
            .take(MAX_LINE as u64 + 1)
            .read_until(b'\n', &mut block.text);
        match read {
            Err(e) => {
                block.text.truncate(start);
                fail(block, e, &mut send);
                return;
            }
            Ok(0) => {
                if !block.lines.is_empty() {
                    send(Ok(block));
                }
                return;
            }
            Ok(_) => {}
        }
        number += 1;
        if block.text.last() == Some(&b'\n') {
            block.text.pop();
        }
        let len = block.text.len() - start;
        let line = if len > MAX_LINE {
            block.text.truncate(start);
            // Skip the rest of the line.
            let mut skipped = len;
            loop {
                let buf = match input.fill_buf() {
                    Ok(b) => b,
                    Err(e) => {
                        fail(block, e, &mut send);
                        return;
                    }
                };
                if buf.is_empty() {
                    break;
                }
                match buf.iter().position(|&b| b == b'\n') {
                    Some(i) => {
                        skipped += i;
                        input.consume(i + 1);
                        break;
                    }
                    None => {
                        skipped += buf.len();
                        let n = buf.len();
                        input.consume(n);
                    }
                }
            }
            Err(skipped)
        } else {
            Ok(start..block.text.len())
        };
        block.lines.push((number, line));
        // Sent when full, or when the next line would wait for the input (an interactive
        // caller's line is answered before it writes the next).
        let full = block.lines.len() >= BLOCK_LINES || block.text.len() >= BLOCK_BYTES;
        if full || input.buffer().is_empty() {
            // The next block as large as this one: a batch's blocks grow once, not each.
            let next = Block {
                text: Vec::with_capacity(block.text.len()),
                lines: Vec::with_capacity(block.lines.len()),
            };
            if !send(Ok(std::mem::replace(&mut block, next))) {
                return;
            }
        }
    }
}

/// A read error after the lines of `block` (answered first).
fn fail(block: Block, e: io::Error, send: &mut impl FnMut(io::Result<Block>) -> bool) {
    if block.lines.is_empty() || send(Ok(block)) {
        send(Err(e));
    }
}

/// The main loop: chunks of waiting lines, answered in parallel, written in order.
fn answer_all<W: Write>(
    rx: &Receiver<io::Result<Block>>,
    out: &mut W,
    threads: usize,
) -> io::Result<()> {
    let mut blocks: Vec<Block> = Vec::new();
    let mut answers: Vec<Vec<u8>> = vec![Vec::new()];
    let mut pending: Option<io::Result<Block>> = None;
    loop {
        // Block for the first block of lines, then take whatever else is waiting.
        let first = match pending.take() {
            Some(b) => b,
            None => match rx.recv() {
                Ok(b) => b,
                Err(_) => return Ok(()),
            },
        };
        let first = first?;
        let mut lines = first.lines.len();
        blocks.push(first);
        let mut drained = false;
        while lines < CHUNK {
            match rx.try_recv() {
                Ok(Ok(b)) => {
                    lines += b.lines.len();
                    blocks.push(b);
                }
                // The lines before a read error are answered first.
                Ok(Err(e)) => {
                    pending = Some(Err(e));
                    break;
                }
                Err(TryRecvError::Empty | TryRecvError::Disconnected) => {
                    drained = true;
                    break;
                }
            }
        }
        {
            let chunk: Vec<Line> = blocks
                .iter()
                .flat_map(|b| {
                    b.lines.iter().map(|(number, r)| Line {
                        number: *number,
                        text: match r {
                            Ok(r) => Ok(b.text.get(r.clone()).unwrap_or_default()),
                            Err(len) => Err(*len),
                        },
                    })
                })
                .collect();
            answer_chunk(&chunk, &mut answers, threads);
        }
        // (Shares beyond this chunk's were cleared: empty.)
        for a in &answers {
            out.write_all(a)?;
        }
        blocks.clear();
        if drained {
            // Nothing was waiting: the caller may be waiting for these answers.
            match rx.try_recv() {
                Ok(b) => pending = Some(b),
                Err(_) => out.flush()?,
            }
        }
    }
}

/// Lines a thread takes at a time from a chunk (small enough to balance the threads when
/// some missions cost far more than others, large enough to make the taking free).
pub const SHARE: usize = 64;

/// Answers `chunk` into `answers` (one buffer per share of [`SHARE`] lines, concatenated in
/// order): the threads take the shares in turn from a shared counter, so none waits while
/// another still has many lines to answer.
fn answer_chunk(chunk: &[Line<'_>], answers: &mut Vec<Vec<u8>>, threads: usize) {
    let shares = chunk.len().div_ceil(SHARE);
    answers.resize_with(shares.max(answers.len()), Vec::new);
    for a in answers.iter_mut() {
        a.clear();
    }
    // Small chunks (interactive use) stay on this thread.
    let threads = if chunk.len() < SHARE {
        1
    } else {
        threads.min(shares)
    };
    if threads <= 1 {
        answer_lines(chunk, &mut answers[0], &mut Scratch::default());
        return;
    }
    let next = AtomicUsize::new(0);
    let slots: Vec<Mutex<&mut Vec<u8>>> = answers.iter_mut().take(shares).map(Mutex::new).collect();
    let work = || {
        let mut scratch = Scratch::default();
        loop {
            let b = next.fetch_add(1, Ordering::Relaxed);
            let lines = chunk.get(b * SHARE..chunk.len().min((b + 1) * SHARE));
            let (Some(lines), Some(slot)) = (lines, slots.get(b)) else {
                return;
            };
            // Each share's slot is taken by one thread only: the lock never waits.
            let mut out = slot.lock().unwrap_or_else(|e| e.into_inner());
            answer_lines(lines, &mut out, &mut scratch);
        }
    };
    std::thread::scope(|scope| {
        for _ in 1..threads {
            scope.spawn(work);
        }
        work();
    });
}

fn answer_lines(lines: &[Line<'_>], out: &mut Vec<u8>, scratch: &mut Scratch) {
    for line in lines {
        answer(line, out, scratch);
    }
}

/// What one line's answer leaves for the next on the same thread: its message, its
/// decoder's lists, its summary's (no allocation per line).
#[derive(Default)]
struct Scratch {
    message: String,
    json: FastJson,
    summary: Option<PlanSummary>,
}

/// The answer to one line (nothing for an empty line).
fn answer(line: &Line<'_>, out: &mut Vec<u8>, scratch: &mut Scratch) {
    let Scratch {
        message,
        json,
        summary,
    } = scratch;
    message.clear();
    let bytes = match line.text {
        Ok(b) => b,
        Err(len) => {
            let _ = write!(
                message,
                "line of {len} bytes, more than the limit of {MAX_LINE} bytes (1 MiB) per mission"
            );
            return write_error(out, message, "input", line.number);
        }
    };
    // The commonest missions straight from their bytes, the rest as text (the same answers).
    let route = match json.parse_route(bytes) {
        Some(route) => route,
        None => {
            let text = match std::str::from_utf8(bytes) {
                Ok(t) => t.trim(),
                Err(e) => {
                    let _ = write!(message, "line is not UTF-8: {e}");
                    return write_error(out, message, "input", line.number);
                }
            };
            if text.is_empty() {
                return;
            }
            mission_file::parse_route_json(text)
        }
    };
    match route {
        Err(e) => {
            let _ = write!(message, "{e}");
            write_error(out, message, "input", line.number);
        }
        Ok(route) => match Trajectory::plan(route) {
            Ok(t) => {
                let summary = match summary {
                    Some(s) => {
                        s.set_trajectory(&t);
                        s
                    }
                    None => summary.insert(PlanSummary::from_trajectory(&t)),
                };
                write_json(out, summary);
                out.push(b'\n');
            }
            Err(e) => {
                let (text, code) = route_error_parts(&e);
                let kind = if code == EXIT_BAD_INPUT {
                    "input"
                } else {
                    "plan"
                };
                let _ = write!(message, "{text}");
                write_error(out, message, kind, line.number);
            }
        },
    }
}

/// A line of a batch that has no plan (its schema: [`write_error`] writes it).
#[derive(Serialize)]
#[cfg_attr(not(test), allow(dead_code))]
struct LineError<'a> {
    /// The mission file error or the planner's `Display`.
    error: &'a str,
    /// `"input"` (malformed mission, or input the planner refuses) or `"plan"` (no plan).
    kind: &'static str,
    /// 1-based line of the input.
    line: u64,
}

/// `serde_json::to_writer` of a [`LineError`], written directly, the strings as serde_json
/// writes them ([`string`]; `tests::errors_are_written_as_serde_json_writes_them`).
fn write_error(out: &mut Vec<u8>, error: &str, kind: &'static str, line: u64) {
    out.extend_from_slice(b"{\"error\":");
    string(out, error);
    out.extend_from_slice(b",\"kind\":");
    string(out, kind);
    out.extend_from_slice(b",\"line\":");
    out.extend_from_slice(itoa::Buffer::new().format(line).as_bytes());
    out.extend_from_slice(b"}\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(input: &str, threads: usize) -> String {
        let mut out = Vec::new();
        batch_with(input.as_bytes(), &mut out, threads).unwrap();
        String::from_utf8(out).unwrap()
    }

    /// Missions of every kind, and lines that fail, in a fixed order.
    fn mixed(n: usize) -> String {
        let mut s = String::new();
        for i in 0..n {
            let x = 1.0 + (i % 37) as f64;
            let line = match i % 7 {
                0 => format!(r#"{{"goal": {{"x": [{x}], "y": [3.0], "z": [1.0]}}}}"#),
                1 => format!(r#"{{"degrees": "3/7", "goal": {{"x": [{x}]}}}}"#),
                2 => format!(r#"{{"objective": "energy", "goal": {{"y": [{x}]}}}}"#),
                3 => format!(r#"{{"model": "small-angle", "goal": {{"x": [{x}], "z": [2.0]}}}}"#),
                4 => r#"{"goal": {"x": [1.0]}, "vehicle": {"mass": -1.0}}"#.to_string(),
                5 => "not json".to_string(),
                _ => String::new(),
            };
            s.push_str(&line);
            s.push('\n');
        }
        s
    }

    #[test]
    fn parallel_answers_equal_serial_answers_in_input_order() {
        let input = mixed(3000);
        let serial = run(&input, 1);
        assert_eq!(run(&input, 2), serial);
        assert_eq!(run(&input, 5), serial);
        // Every non-empty line is answered once, errors carry their line numbers in order.
        assert_eq!(serial.lines().count(), 3000 - 3000 / 7);
        let numbers: Vec<u64> = serial
            .lines()
            .filter_map(|l| l.split("\"line\":").nth(1))
            .map(|n| n.trim_end_matches('}').parse().unwrap())
            .collect();
        assert!(numbers.windows(2).all(|w| w[0] < w[1]), "{numbers:?}");
    }

    #[test]
    fn a_line_over_the_limit_is_refused_and_the_next_one_answered() {
        let long = format!(
            "{{\"goal\": {{\"x\": [1.0]}}, \"pad\": \"{}\"}}",
            "a".repeat(MAX_LINE)
        );
        let input = format!("{long}\n{{\"goal\": {{\"x\": [2.0]}}}}\n");
        let out = run(&input, 2);
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), 2, "{out:.300}");
        assert!(
            lines[0].contains("more than the limit of 1048576 bytes")
                && lines[0].contains("\"line\":1"),
            "{}",
            lines[0]
        );
        assert!(lines[1].starts_with("{\"tf\":"), "{}", lines[1]);
    }

    #[test]
    fn errors_are_written_as_serde_json_writes_them() {
        for (error, kind, line) in [
            ("plain", "input", 1),
            ("F1'' + g \"quoted\"\n\t\\ \u{1} \u{e9}", "plan", u64::MAX),
            ("", "plan", 0),
        ] {
            let mut out = Vec::new();
            write_error(&mut out, error, kind, line);
            let mut serde = serde_json::to_vec(&LineError { error, kind, line }).unwrap();
            serde.push(b'\n');
            assert_eq!(out, serde);
        }
    }

    /// `read_blocks` of `input` read `step` bytes at a time: the blocks' lines as text.
    fn blocks_of(input: &[u8], step: usize) -> Vec<Vec<(u64, Result<String, usize>)>> {
        struct Trickle<'a>(&'a [u8], usize);
        impl Read for Trickle<'_> {
            fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
                let n = self.0.len().min(self.1).min(buf.len());
                buf[..n].copy_from_slice(&self.0[..n]);
                self.0 = &self.0[n..];
                Ok(n)
            }
        }
        let mut blocks = Vec::new();
        read_blocks(Trickle(input, step), |b| {
            let b = b.unwrap();
            let lines = b.lines.iter().map(|(n, r)| {
                (
                    *n,
                    r.clone()
                        .map(|r| String::from_utf8(b.text[r].to_vec()).unwrap()),
                )
            });
            blocks.push(lines.collect());
            true
        });
        blocks
    }

    /// Every line once, in order, numbered; a line arriving on its own (an interactive
    /// caller) is a block of its own; a large input fills blocks up to their limits.
    #[test]
    fn blocks_hold_every_line_in_order_and_wait_for_nothing() {
        let input: String = (0..3000).map(|i| format!("line {i}\n")).collect();
        for step in [1, 7, 1 << 20] {
            let blocks = blocks_of(input.as_bytes(), step);
            let lines: Vec<_> = blocks.iter().flatten().cloned().collect();
            assert_eq!(lines.len(), 3000);
            for (i, (n, text)) in lines.iter().enumerate() {
                assert_eq!(
                    (*n, text.as_deref()),
                    (i as u64 + 1, Ok(&*format!("line {i}")))
                );
            }
            assert!(blocks
                .iter()
                .all(|b| !b.is_empty() && b.len() <= BLOCK_LINES));
            if step == 1 {
                // Each line waits for its last byte: sent before the next is read.
                assert_eq!(blocks.len(), 3000);
            }
            if step == 1 << 20 {
                // The reader's buffer holds 64 KiB at a time.
                assert!(blocks.len() < 3000 / 100, "{}", blocks.len());
            }
        }
        // A last line without its newline, and a line over the limit between two others.
        let long = format!("a\n{}\nb", "x".repeat(MAX_LINE + 3));
        let lines: Vec<_> = blocks_of(long.as_bytes(), 1 << 20).concat();
        assert_eq!(
            lines,
            vec![
                (1, Ok("a".into())),
                (2, Err(MAX_LINE + 3)),
                (3, Ok("b".into()))
            ]
        );
    }

    /// A read error ends the batch with that error, after the answers of every whole line
    /// read before it.
    #[test]
    fn the_lines_before_a_read_error_are_answered() {
        struct Failing<'a>(&'a [u8]);
        impl Read for Failing<'_> {
            fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
                if self.0.is_empty() {
                    return Err(io::Error::other("the disk went away"));
                }
                let n = self.0.len().min(buf.len());
                buf[..n].copy_from_slice(&self.0[..n]);
                self.0 = &self.0[n..];
                Ok(n)
            }
        }
        for threads in [1, 2] {
            let input = format!("{}{{\"goal\"", "{\"goal\": {\"x\": [1.0]}}\n".repeat(3));
            let mut out = Vec::new();
            let r = batch_with(Failing(input.as_bytes()), &mut out, threads);
            assert_eq!(r.unwrap_err().to_string(), "the disk went away");
            let out = String::from_utf8(out).unwrap();
            assert_eq!(
                out.lines().filter(|l| l.starts_with("{\"tf\":")).count(),
                3,
                "{out}"
            );
        }
    }

    #[test]
    fn a_line_at_the_limit_is_read() {
        let base = r#"{"goal": {"x": [1.0]}}"#;
        let line = format!("{base}{}", " ".repeat(MAX_LINE - base.len()));
        assert_eq!(line.len(), MAX_LINE);
        let out = run(&format!("{line}\n"), 1);
        assert!(out.starts_with("{\"tf\":"), "{out:.300}");
    }
}
