//! The desktop's `--serial` over a pseudo-terminal: the lab opens the pty's slave as it would
//! `/dev/ttyACM0` (raw, at the baud rate asked for); bytes written to the master arrive through
//! the `Port` in order, whatever they are; closing the master (the board unplugged) closes
//! the port with a reason; a closed port lets the device go; a flood that is not polled is
//! dropped and counted, never held. Also the command line's `--serial`/`--baud`.
#![cfg(not(target_arch = "wasm32"))]
#![cfg(unix)]

use std::fs::File;
use std::io::Write as _;
use std::os::fd::OwnedFd;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use fluxgate_lab::live::device::{self, Device, DevicePort};
use fluxgate_lab::live::port::{Port, PortEvent};
use rustix::fs::{Mode, OFlags};
use rustix::pty::{OpenptFlags, grantpt, openpt, ptsname, unlockpt};
use rustix::termios::{InputModes, LocalModes};

/// A pseudo-terminal: its master (the board's end) and its slave's path (the lab's end).
fn pty() -> (File, PathBuf) {
    let master: OwnedFd = openpt(OpenptFlags::RDWR | OpenptFlags::NOCTTY).expect("openpt");
    grantpt(&master).expect("grantpt");
    unlockpt(&master).expect("unlockpt");
    let name = ptsname(&master, Vec::new()).expect("ptsname");
    let path = PathBuf::from(name.to_str().expect("a UTF-8 pty name"));
    (File::from(master), path)
}

/// Polls `port` (`max_bytes` a poll) until `done` says so, or fails after 10 s.
fn poll_until(
    port: &mut DevicePort,
    max_bytes: usize,
    mut done: impl FnMut(&[PortEvent]) -> bool,
) -> Vec<PortEvent> {
    let start = Instant::now();
    let mut events = Vec::new();
    while !done(&events) {
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "timed out; so far {events:?}"
        );
        let new = port.poll(max_bytes);
        if new.is_empty() {
            std::thread::sleep(Duration::from_millis(2));
        }
        for event in &new {
            if let PortEvent::Bytes(chunk) = event {
                assert!(
                    !chunk.is_empty() && chunk.len() <= max_bytes,
                    "{}",
                    chunk.len()
                );
            }
        }
        events.extend(new);
    }
    events
}

fn bytes_of(events: &[PortEvent]) -> Vec<u8> {
    events
        .iter()
        .filter_map(|e| match e {
            PortEvent::Bytes(b) => Some(b.as_slice()),
            _ => None,
        })
        .flatten()
        .copied()
        .collect()
}

fn opened(events: &[PortEvent]) -> bool {
    events.iter().any(|e| matches!(e, PortEvent::Opened { .. }))
}

fn closed(events: &[PortEvent]) -> Option<&Option<String>> {
    events.iter().find_map(|e| match e {
        PortEvent::Closed { reason } => Some(reason),
        _ => None,
    })
}

#[test]
fn bytes_written_to_the_master_arrive_in_order_and_unplugging_closes_with_a_reason() {
    let (mut master, path) = pty();
    let mut port = device::open(&Device::Path(path.clone()), 250_000);
    let events = poll_until(&mut port, 7, opened);
    assert_eq!(
        events,
        [PortEvent::Opened {
            name: path.display().to_string()
        }]
    );

    // The lab's end is raw at the rate asked for (a rate with no B constant: 250 000).
    let probe = rustix::fs::open(
        &path,
        OFlags::RDONLY | OFlags::NOCTTY | OFlags::NONBLOCK,
        Mode::empty(),
    )
    .expect("the slave opens");
    let termios = rustix::termios::tcgetattr(&probe).expect("tcgetattr");
    assert_eq!(termios.output_speed(), 250_000);
    assert_eq!(termios.input_speed(), 250_000);
    assert!(
        !termios
            .local_modes
            .intersects(LocalModes::ICANON | LocalModes::ECHO | LocalModes::ISIG)
    );
    assert!(
        !termios
            .input_modes
            .intersects(InputModes::ICRNL | InputModes::IXON | InputModes::ISTRIP)
    );
    drop(probe);

    // Lines with every ending, then every byte value, in chunks of several sizes.
    let mut sent = b"Raw:1,2,3,4,5,6,7,8,9\rRaw:10,20,30,0,0,0,-1,-2,-3\n\
                     Uni:0.1,0.2,9.8,0,0,0,20.5,1.25,-40\r\n"
        .to_vec();
    sent.extend((0..=255u8).cycle().take(3 * 256));
    for chunk in sent.chunks(97) {
        master.write_all(chunk).expect("the master takes bytes");
        master.flush().expect("flush");
    }
    let events = poll_until(&mut port, 7, |e| bytes_of(e).len() >= sent.len());
    assert_eq!(bytes_of(&events), sent, "the bytes, in order, as sent");
    assert!(closed(&events).is_none());

    // Unplugged: the master closes.
    drop(master);
    let events = poll_until(&mut port, 7, |e| closed(e).is_some());
    assert!(bytes_of(&events).is_empty(), "{events:?}");
    let reason = closed(&events).expect("closed").clone();
    assert_eq!(
        reason.as_deref(),
        Some("The board was unplugged, or the device hung up.")
    );
    assert!(port.poll(64).is_empty(), "nothing after Closed");
    assert_eq!(port.dropped_bytes(), 0);
}

#[test]
fn a_closed_port_lets_the_device_go_and_reconnecting_reads_it_again() {
    let (mut master, path) = pty();
    let device = Device::Path(path);
    let mut first = device::open(&device, 115_200);
    poll_until(&mut first, 4096, opened);
    first.close();
    assert_eq!(first.poll(4096), [PortEvent::Closed { reason: None }]);
    assert!(first.poll(4096).is_empty());
    // Its thread stops within its wake-up time; the bytes written after that are all the new
    // port's (a thread still reading would take some).
    std::thread::sleep(Duration::from_millis(u64::from(device::WAKE_MS) * 3));
    let mut second = device::open(&device, 115_200);
    poll_until(&mut second, 4096, opened);
    let sent: Vec<u8> = (0..20_000u32).map(|i| (i % 251) as u8).collect();
    master.write_all(&sent).expect("write");
    let events = poll_until(&mut second, 4096, |e| bytes_of(e).len() >= sent.len());
    assert_eq!(bytes_of(&events), sent);
}

#[test]
fn a_flood_that_is_not_polled_is_dropped_and_counted_never_held() {
    let (mut master, path) = pty();
    let mut port = device::open(&Device::Path(path), 2_000_000);
    poll_until(&mut port, 4096, opened);
    // 4 MiB while nothing polls: far more than the channel holds.
    let sent: Vec<u8> = (0..4u32 << 20)
        .map(|i| b"0123456789,\r\n"[(i % 13) as usize])
        .collect();
    let writer = std::thread::spawn(move || {
        master.write_all(&sent).expect("write");
        (master, sent.len())
    });
    let (master, written) = writer.join().expect("the writer");
    // The last bytes may still be in the pty: poll until all are accounted for.
    let held_at_most = device::CHANNEL_CHUNKS * device::CHUNK_BYTES;
    let mut received = 0;
    let start = Instant::now();
    loop {
        let events = port.poll(usize::MAX);
        received += bytes_of(&events).len();
        let dropped = usize::try_from(port.dropped_bytes()).expect("fits");
        if received + dropped == written {
            assert!(dropped > 0 && received <= held_at_most + 64 * 1024);
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "{received} received + {dropped} dropped of {written}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    drop(master);
}

#[test]
fn a_file_is_read_to_its_end_and_a_missing_one_is_named() {
    let dir = std::env::temp_dir().join(format!("fluxgate-serial-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("session.txt");
    let text = b"Raw:1,2,3,0,0,0,4,5,6\r\n".repeat(500);
    std::fs::write(&file, &text).expect("write");
    let mut port = device::open(&Device::Path(file), 9600);
    let events = poll_until(&mut port, 1000, |e| closed(e).is_some());
    assert!(matches!(events.first(), Some(PortEvent::Opened { .. })));
    assert_eq!(bytes_of(&events), text);
    assert_eq!(
        closed(&events).expect("closed").as_deref(),
        Some("The input ended.")
    );

    let missing = dir.join("no-such-device");
    let mut port = device::open(&Device::Path(missing.clone()), 9600);
    let events = poll_until(&mut port, 1000, |e| closed(e).is_some());
    let reason = closed(&events).expect("closed").clone().expect("a reason");
    assert!(!opened(&events));
    assert!(
        reason.contains(&missing.display().to_string()) && reason.contains("No such file"),
        "{reason}"
    );
}

#[test]
fn the_command_line_names_the_device_and_its_baud_rate() {
    let args = |a: &[&str]| device::from_args(a.iter().map(|s| (*s).to_owned()));
    assert_eq!(args(&[]), Ok(None));
    assert_eq!(
        args(&["--serial", "/dev/ttyACM0", "--baud", "9600"]),
        Ok(Some((Device::Path("/dev/ttyACM0".into()), 9600)))
    );
    assert_eq!(args(&["--serial=-"]), Ok(Some((Device::Stdin, 115_200))));
    assert_eq!(args(&["--help"]), Err(String::new()));
    for (bad, said) in [
        (&["--baud", "9600"][..], "--baud goes with --serial"),
        (&["--serial"][..], "--serial needs a value"),
        (
            &["--serial", "-", "--baud", "fast"][..],
            "`fast` is not a baud rate from 9600 to 2000000",
        ),
        (
            &["--serial", "-", "--baud", "3000000"][..],
            "`3000000` is not a baud rate",
        ),
        (&["--port", "x"][..], "unknown argument `--port`"),
    ] {
        let why = args(bad).expect_err("refused");
        assert!(why.contains(said), "{bad:?}: {why}");
    }
}
