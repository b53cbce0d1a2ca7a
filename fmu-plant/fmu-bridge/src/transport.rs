//! The link to the robot, behind a small trait so another one (a different SDK version's
//! socket, shared memory, ROS 2) can be added without touching the bridge.
//!
//! A transport moves whole datagrams: [`Transport::send`] one, [`Transport::try_recv`] the
//! next one waiting, never blocking. What the datagrams mean is [`crate::wire`]'s business.

use std::collections::VecDeque;
use std::io;
use std::net::{SocketAddr, ToSocketAddrs, UdpSocket};
use std::sync::{Arc, Mutex};

/// A datagram link.
pub trait Transport: Send {
    /// Sends one datagram.
    fn send(&mut self, datagram: &[u8]) -> io::Result<()>;
    /// The next datagram waiting, copied into `buf`; its length (datagrams longer than `buf`
    /// are reported with their true length `> buf.len()` where the transport knows it, and are
    /// never accepted by the decoder), or `None` if none is waiting.
    fn try_recv(&mut self, buf: &mut [u8]) -> io::Result<Option<usize>>;
    /// Where the datagrams go, for messages.
    fn describe(&self) -> String;
}

/// UDP, as the SDK speaks it: the robot at `remote`, datagrams from anyone else ignored.
#[derive(Debug)]
pub struct UdpTransport {
    socket: UdpSocket,
    remote: SocketAddr,
}

impl UdpTransport {
    /// Binds `local` (e.g. `0.0.0.0:8080`, or port 0 for any) and talks to `remote`.
    pub fn open(local: &str, remote: &str) -> io::Result<Self> {
        let remote = remote.to_socket_addrs()?.next().ok_or_else(|| {
            io::Error::new(io::ErrorKind::InvalidInput, format!("{remote}: no address"))
        })?;
        let socket = UdpSocket::bind(local)?;
        socket.set_nonblocking(true)?;
        Ok(Self { socket, remote })
    }

    /// `local -> remote`, for messages.
    pub fn describe_short(&self) -> String {
        Transport::describe(self)
    }

    /// The bound local address.
    pub fn local_addr(&self) -> io::Result<SocketAddr> {
        self.socket.local_addr()
    }
}

impl Transport for UdpTransport {
    fn send(&mut self, datagram: &[u8]) -> io::Result<()> {
        match self.socket.send_to(datagram, self.remote) {
            Ok(_) => Ok(()),
            // Loopback with nobody listening: the kernel reports the previous datagram's ICMP
            // "port unreachable" on a later call. Not an error of this send.
            Err(e) if e.kind() == io::ErrorKind::ConnectionRefused => Ok(()),
            Err(e) => Err(e),
        }
    }

    fn try_recv(&mut self, buf: &mut [u8]) -> io::Result<Option<usize>> {
        loop {
            match self.socket.recv_from(buf) {
                Ok((n, from)) if from == self.remote => return Ok(Some(n)),
                Ok(_) => continue, // someone else's datagram
                Err(e) if e.kind() == io::ErrorKind::WouldBlock => return Ok(None),
                Err(e) if e.kind() == io::ErrorKind::ConnectionRefused => continue,
                Err(e) => return Err(e),
            }
        }
    }

    fn describe(&self) -> String {
        format!(
            "udp {} -> {}",
            self.socket
                .local_addr()
                .map_or("?".to_string(), |a| a.to_string()),
            self.remote
        )
    }
}

/// One end of an in-memory link (tests, and a place to inject loss or corruption).
#[derive(Clone, Debug)]
pub struct MemoryTransport {
    inbox: Arc<Mutex<VecDeque<Vec<u8>>>>,
    outbox: Arc<Mutex<VecDeque<Vec<u8>>>>,
}

impl MemoryTransport {
    /// Two connected ends.
    pub fn pair() -> (MemoryTransport, MemoryTransport) {
        let a = Arc::new(Mutex::new(VecDeque::new()));
        let b = Arc::new(Mutex::new(VecDeque::new()));
        (
            MemoryTransport {
                inbox: a.clone(),
                outbox: b.clone(),
            },
            MemoryTransport {
                inbox: b,
                outbox: a,
            },
        )
    }
}

fn poisoned() -> io::Error {
    io::Error::other("memory transport: a thread panicked holding the queue")
}

impl Transport for MemoryTransport {
    fn send(&mut self, datagram: &[u8]) -> io::Result<()> {
        self.outbox
            .lock()
            .map_err(|_| poisoned())?
            .push_back(datagram.to_vec());
        Ok(())
    }

    fn try_recv(&mut self, buf: &mut [u8]) -> io::Result<Option<usize>> {
        let Some(d) = self.inbox.lock().map_err(|_| poisoned())?.pop_front() else {
            return Ok(None);
        };
        let n = d.len().min(buf.len());
        buf[..n].copy_from_slice(&d[..n]);
        Ok(Some(d.len()))
    }

    fn describe(&self) -> String {
        "memory".into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn udp_loopback_moves_datagrams_and_ignores_strangers() {
        let mut a = UdpTransport::open("127.0.0.1:0", "127.0.0.1:9").unwrap();
        let a_addr = a.local_addr().unwrap().to_string();
        let mut b = UdpTransport::open("127.0.0.1:0", &a_addr).unwrap();
        a.remote = b.local_addr().unwrap();
        let stranger = UdpSocket::bind("127.0.0.1:0").unwrap();
        stranger.send_to(b"not from b", &a_addr).unwrap();
        b.send(b"hello").unwrap();
        let mut buf = [0u8; 16];
        let mut got = None;
        for _ in 0..1000 {
            if let Some(n) = a.try_recv(&mut buf).unwrap() {
                got = Some(buf[..n].to_vec());
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        assert_eq!(got.as_deref(), Some(&b"hello"[..]));
        assert_eq!(a.try_recv(&mut buf).unwrap(), None);
    }

    #[test]
    fn memory_pair_is_a_fifo_each_way() {
        let (mut a, mut b) = MemoryTransport::pair();
        a.send(b"1").unwrap();
        a.send(b"22").unwrap();
        let mut buf = [0u8; 4];
        assert_eq!(b.try_recv(&mut buf).unwrap(), Some(1));
        assert_eq!(b.try_recv(&mut buf).unwrap(), Some(2));
        assert_eq!(&buf[..2], b"22");
        assert_eq!(b.try_recv(&mut buf).unwrap(), None);
        assert_eq!(a.try_recv(&mut buf).unwrap(), None);
    }
}
