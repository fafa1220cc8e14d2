//! `quadplan plan --jsonl`: one JSON mission per input line, one JSON answer per output line,
//! in input order, planned on every core.
//!
//! A reader thread takes lines off the input into a bounded queue; the main thread takes
//! what is waiting (up to [`CHUNK`] lines), answers them on all cores and writes the answers
//! in order. When nothing more is waiting it flushes, so an interactive caller that writes one
//! line and waits gets its answer at once, while a large batch is planned in parallel and
//! written in large blocks. Memory stays bounded: at most [`QUEUE`] lines wait, each at most
//! [`MAX_LINE`] bytes.

use std::fmt::Write as _;
use std::io::{self, BufRead, BufReader, BufWriter, Read, Write};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{self, Receiver, TryRecvError};
use std::sync::Mutex;

use serde::Serialize;

use super::plan::route_error;
use super::summary::{write_json, PlanSummary};
use super::EXIT_BAD_INPUT;
use crate::mission_file;
use crate::trajectory::Trajectory;

/// Lines answered together (split across the cores).
pub const CHUNK: usize = 4096;
/// Lines read ahead at most.
pub const QUEUE: usize = 2 * CHUNK;
/// The longest mission line accepted, bytes (without its newline): a mission's limit. A
/// longer line is answered with an `"input"` error and skipped.
pub const MAX_LINE: usize = mission_file::MAX_MISSION_BYTES;

/// One input line: its 1-based number and its bytes, or that it was too long.
struct Line {
    number: u64,
    text: Result<Vec<u8>, usize>,
}

/// Answers every non-empty line of `input` on `output`, on all cores.
pub fn batch<R: Read + Send, W: Write>(input: R, output: W) -> io::Result<()> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    batch_with(input, output, threads)
}

/// [`batch`] on `threads` threads (1: all on the calling thread).
pub fn batch_with<R: Read + Send, W: Write>(input: R, output: W, threads: usize) -> io::Result<()> {
    let mut out = BufWriter::with_capacity(1 << 16, output);
    let (tx, rx) = mpsc::sync_channel::<io::Result<Line>>(QUEUE);
    std::thread::scope(|scope| {
        scope.spawn(move || read_lines(input, |line| tx.send(line).is_ok()));
        let result = answer_all(&rx, &mut out, threads.max(1));
        // Dropping the receiver ends the reader at its next line.
        drop(rx);
        result
    })?;
    out.flush()
}

/// The reader: every line (without its newline) to `send`, until the input ends or `send`
/// refuses.
fn read_lines<R: Read>(input: R, mut send: impl FnMut(io::Result<Line>) -> bool) {
    let mut input = BufReader::with_capacity(1 << 16, input);
    let mut number = 0u64;
    loop {
        let mut bytes = Vec::new();
        let read = (&mut input)
            .take(MAX_LINE as u64 + 1)
            .read_until(b'\n', &mut bytes);
        match read {
            Err(e) => {
                send(Err(e));
                return;
            }
            Ok(0) => return,
            Ok(_) => {}
        }
        number += 1;
        if bytes.last() == Some(&b'\n') {
            bytes.pop();
        }
        let text = if bytes.len() > MAX_LINE {
            // Skip the rest of the line.
            let mut skipped = bytes.len();
            loop {
                let buf = match input.fill_buf() {
                    Ok(b) => b,
                    Err(e) => {
                        send(Err(e));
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
            Ok(bytes)
        };
        if !send(Ok(Line { number, text })) {
            return;
        }
    }
}

/// The main loop: chunks of waiting lines, answered in parallel, written in order.
fn answer_all<W: Write>(
    rx: &Receiver<io::Result<Line>>,
    out: &mut W,
    threads: usize,
) -> io::Result<()> {
    let mut chunk: Vec<Line> = Vec::with_capacity(CHUNK);
    let mut answers: Vec<Vec<u8>> = vec![Vec::new()];
    let mut pending: Option<io::Result<Line>> = None;
    loop {
        // Block for the first line, then take whatever else is waiting.
        let first = match pending.take() {
            Some(l) => l,
            None => match rx.recv() {
                Ok(l) => l,
                Err(_) => return Ok(()),
            },
        };
        chunk.push(first?);
        let mut drained = false;
        while chunk.len() < CHUNK {
            match rx.try_recv() {
                Ok(l) => chunk.push(l?),
                Err(TryRecvError::Empty | TryRecvError::Disconnected) => {
                    drained = true;
                    break;
                }
            }
        }
        answer_chunk(&chunk, &mut answers, threads);
        // (Blocks beyond this chunk's were cleared: empty.)
        for a in &answers {
            out.write_all(a)?;
        }
        chunk.clear();
        if drained {
            // Nothing was waiting: the caller may be waiting for these answers.
            match rx.try_recv() {
                Ok(l) => pending = Some(l),
                Err(_) => out.flush()?,
            }
        }
    }
}

/// Lines a thread takes at a time from a chunk (small enough to balance the threads when
/// some missions cost far more than others, large enough to make the taking free).
pub const BLOCK: usize = 64;

/// Answers `chunk` into `answers` (one buffer per block of [`BLOCK`] lines, concatenated in
/// order): the threads take the blocks in turn from a shared counter, so none waits while
/// another still has many lines to answer.
fn answer_chunk(chunk: &[Line], answers: &mut Vec<Vec<u8>>, threads: usize) {
    let blocks = chunk.len().div_ceil(BLOCK);
    answers.resize_with(blocks.max(answers.len()), Vec::new);
    for a in answers.iter_mut() {
        a.clear();
    }
    // Small chunks (interactive use) stay on this thread.
    let threads = if chunk.len() < BLOCK {
        1
    } else {
        threads.min(blocks)
    };
    if threads <= 1 {
        answer_lines(chunk, &mut answers[0]);
        return;
    }
    let next = AtomicUsize::new(0);
    let slots: Vec<Mutex<&mut Vec<u8>>> = answers.iter_mut().take(blocks).map(Mutex::new).collect();
    let work = || loop {
        let b = next.fetch_add(1, Ordering::Relaxed);
        let lines = chunk.get(b * BLOCK..chunk.len().min((b + 1) * BLOCK));
        let (Some(lines), Some(slot)) = (lines, slots.get(b)) else {
            return;
        };
        // Each block's slot is taken by one thread only: the lock never waits.
        let mut out = slot.lock().unwrap_or_else(|e| e.into_inner());
        answer_lines(lines, &mut out);
    };
    std::thread::scope(|scope| {
        for _ in 1..threads {
            scope.spawn(work);
        }
        work();
    });
}

fn answer_lines(lines: &[Line], out: &mut Vec<u8>) {
    let mut message = String::new();
    for line in lines {
        answer(line, out, &mut message);
    }
}

/// The answer to one line (nothing for an empty line).
fn answer(line: &Line, out: &mut Vec<u8>, message: &mut String) {
    message.clear();
    let bytes = match &line.text {
        Ok(b) => b,
        Err(len) => {
            let _ = write!(
                message,
                "line of {len} bytes, more than the limit of {MAX_LINE} bytes (1 MiB) per mission"
            );
            return write_error(out, message, "input", line.number);
        }
    };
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
    match mission_file::parse_route_json(text) {
        Err(e) => {
            let _ = write!(message, "{e}");
            write_error(out, message, "input", line.number);
        }
        Ok(route) => match Trajectory::plan(route) {
            Ok(t) => {
                write_json(out, &PlanSummary::from_trajectory(&t));
                out.push(b'\n');
            }
            Err(e) => {
                let (text, code) = route_error(&e);
                let kind = if code == EXIT_BAD_INPUT {
                    "input"
                } else {
                    "plan"
                };
                write_error(out, &text, kind, line.number);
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

/// `serde_json::to_writer` of a [`LineError`], the message through serde_json (escapes), the
/// rest directly (`tests::errors_are_written_as_serde_json_writes_them`).
fn write_error(out: &mut Vec<u8>, error: &str, kind: &'static str, line: u64) {
    out.extend_from_slice(b"{\"error\":");
    // Writing into a Vec cannot fail.
    let _ = serde_json::to_writer(&mut *out, error);
    out.extend_from_slice(b",\"kind\":");
    let _ = serde_json::to_writer(&mut *out, kind);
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

    #[test]
    fn a_line_at_the_limit_is_read() {
        let base = r#"{"goal": {"x": [1.0]}}"#;
        let line = format!("{base}{}", " ".repeat(MAX_LINE - base.len()));
        assert_eq!(line.len(), MAX_LINE);
        let out = run(&format!("{line}\n"), 1);
        assert!(out.starts_with("{\"tf\":"), "{out:.300}");
    }
}
