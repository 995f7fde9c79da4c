//! vision_perception's networks: loaded (sha256 checked) when the node starts and, while
//! they cannot be, tried again every 10 s (`status::ModelRetry`), so fetching the models
//! later makes a running node see; each new reason it cannot is logged once.

use std::path::PathBuf;

use considerate_vision::pipeline::{Config, Perception};
use considerate_vision::runtime::{Networks, Options};
use considerate_vision::status::ModelRetry;

use crate::vision_settings::{Knowledge, Settings};

pub struct Models {
    dir: PathBuf,
    options: Options,
    config: Config,
    pub perception: Option<Perception>,
    pub retry: ModelRetry,
}

impl Models {
    /// The models of `~model_dir`, to be loaded (`try_load`).
    pub fn new(s: &Settings) -> Models {
        Models {
            dir: s.model_dir.clone(),
            options: Options {
                threads: s.threads,
                people: s.people_model,
                objects: s.object_model,
                ..Options::default()
            },
            config: s.config.clone(),
            perception: None,
            retry: ModelRetry::default(),
        }
    }

    pub fn dir(&self) -> &std::path::Path {
        &self.dir
    }

    /// Load the networks when that is due at `now` (monotonic seconds).
    pub fn try_load(&mut self, now: f64, k: &Knowledge) {
        if !self.retry.due(now) {
            return;
        }
        match Networks::load(&self.dir, &self.options) {
            Ok(networks) => {
                rosrust::ros_info!(
                    "vision_perception: models loaded from {} (sha256 verified; people model {}, \
                     objects {})",
                    self.dir.display(),
                    self.options.people.name(),
                    self.options.object_model().name()
                );
                self.perception = Some(Perception::new(
                    networks,
                    k.table.clone(),
                    k.rooms.clone(),
                    self.config.clone(),
                ));
                self.retry.loaded();
            }
            Err(e) => {
                if self.retry.failed(e.to_string()) {
                    rosrust::ros_err!("vision_perception: cannot see: {e} (retrying every 10 s)");
                }
            }
        }
    }
}
