//! Building a master from an SSD written by a test.

use std::path::{Path, PathBuf};

use fmi_master::Overrides;
use fmi_master::VarInfo;
use fmi_master::{load, open, Loaded, Opened};
use fmi_master::{Master, MasterConfig, RunError};

pub struct Sim {
    pub dir: tempfile::TempDir,
    pub loaded: Loaded,
    pub opened: Opened,
}

impl Sim {
    /// Writes `ssd` to `<tmp>/sys/SystemStructure.ssd` after `setup` has put FMUs in
    /// `<tmp>/sys`, then loads, opens and binds it.
    pub fn new(ssd: &str, setup: impl FnOnce(&Path)) -> Sim {
        Sim::try_new(ssd, setup).unwrap_or_else(|e| panic!("{e}"))
    }

    pub fn try_new(ssd: &str, setup: impl FnOnce(&Path)) -> Result<Sim, fmi_master::PrepareError> {
        let dir = tempfile::tempdir().unwrap();
        let sys = dir.path().join("sys");
        std::fs::create_dir(&sys).unwrap();
        setup(&sys);
        std::fs::write(sys.join("SystemStructure.ssd"), ssd).unwrap();
        let loaded = load(&sys, &Overrides::default(), &[])?;
        let opened = open(&loaded.spec)?;
        Ok(Sim {
            dir,
            loaded,
            opened,
        })
    }

    pub fn sys(&self) -> PathBuf {
        self.dir.path().join("sys")
    }

    pub fn var(&self, component: &str, name: &str) -> (usize, VarInfo) {
        let b = &self.opened.bound;
        let c = b
            .component_index(component)
            .unwrap_or_else(|| panic!("no component {component}"));
        let v = b
            .variable(c, name)
            .unwrap_or_else(|| panic!("no variable {component}.{name}"));
        (c, v)
    }

    /// A master observing `observed` (`("Comp", "var")`), observer slots in that order.
    pub fn master(&self, observed: &[(&str, &str)]) -> Result<Master, RunError> {
        let observed: Vec<(usize, VarInfo)> =
            observed.iter().map(|(c, v)| self.var(c, v)).collect();
        Master::new(MasterConfig {
            bound: &self.opened.bound,
            fmus: self.opened.component_fmus(&self.loaded.spec),
            observed: &observed,
            clocks: &[],
            fmu_logging: false,
        })
    }
}
