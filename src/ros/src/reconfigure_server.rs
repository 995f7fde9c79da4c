//! dynamic_reconfigure's server protocol over considerate_nav::reconfigure's tables, so
//! rqt_reconfigure and `dynparam` work on our nodes as on upstream's: per server
//! `<ns>/parameter_descriptions` (dynamic_reconfigure/ConfigDescription, latched),
//! `<ns>/parameter_updates` (dynamic_reconfigure/Config, latched) and the service
//! `<ns>/set_parameters` (dynamic_reconfigure/Reconfigure).
//!
//! A request's values (unknown names are ignored, as upstream's servers do) are brought
//! into range, written to the private parameters they are read from, and the node's
//! `apply` reads its parameters again, applies them and returns the tables as they now
//! are; every server whose values changed (a setting two servers share, a clamp) sends
//! its new values, and the reply is the server's values in force.
use crate::error::{Error, Result};
use crate::node::{advertise_latched, lock};
use crate::publish::SendLogged;
use considerate_nav::reconfigure::{Kind, Server, Setting};
use rosrust_msg::dynamic_reconfigure::{
    BoolParameter, Config, ConfigDescription, DoubleParameter, Group, GroupState, IntParameter,
    ParamDescription, Reconfigure, ReconfigureRes,
};
use std::sync::{Arc, Mutex};

/// The node's re-read of its parameters: applies them, returns the tables now in force.
pub type Apply = Box<dyn Fn() -> Vec<Server> + Send + Sync>;

struct Shared {
    tables: Vec<Server>,
    updates: Vec<rosrust::Publisher<Config>>,
    apply: Apply,
}

/// The node's reconfigure servers; they last as long as this.
pub struct ReconfigureServers {
    _descriptions: Vec<rosrust::Publisher<ConfigDescription>>,
    _services: Vec<rosrust::Service>,
}

/// Serve `tables` (the node's servers at start) under the node's private namespace.
pub fn serve(node: &str, tables: Vec<Server>, apply: Apply) -> Result<ReconfigureServers> {
    let topic = |ns: &str, name: &str| {
        if ns.is_empty() {
            format!("~{name}")
        } else {
            format!("~{ns}/{name}")
        }
    };
    let mut descriptions = vec![];
    let mut updates = vec![];
    let namespaces: Vec<String> = tables.iter().map(|t| t.ns.clone()).collect();
    for t in &tables {
        let d = advertise_latched(&topic(&t.ns, "parameter_descriptions"), 1)?;
        d.send_logged(description(t));
        let u = advertise_latched(&topic(&t.ns, "parameter_updates"), 1)?;
        u.send_logged(config(&t.settings, |s| s.value));
        descriptions.push(d);
        updates.push(u);
    }
    let shared = Arc::new(Mutex::new(Shared { tables, updates, apply }));
    let mut services = vec![];
    for (i, ns) in namespaces.iter().enumerate() {
        let (sh, node) = (shared.clone(), node.to_string());
        let name = topic(ns, "set_parameters");
        let service = rosrust::service::<Reconfigure, _>(&name, move |req| {
            Ok(ReconfigureRes { config: set(&mut lock(&sh), i, &req.config, &node) })
        })
        .map_err(|e| Error::ros(format!("advertise service {name}"), e))?;
        services.push(service);
    }
    Ok(ReconfigureServers { _descriptions: descriptions, _services: services })
}

/// One set_parameters call on server `i`.
fn set(sh: &mut Shared, i: usize, req: &Config, node: &str) -> Config {
    let ns = sh.tables[i].ns.clone();
    let requested = req
        .bools
        .iter()
        .map(|b| (b.name.as_str(), f64::from(b.value)))
        .chain(req.ints.iter().map(|v| (v.name.as_str(), v.value as f64)))
        .chain(req.doubles.iter().map(|v| (v.name.as_str(), v.value)));
    let mut changed = vec![];
    for (name, v) in requested {
        let Some(s) = sh.tables[i].setting(name) else { continue };
        let v = s.admit(v);
        if let Err(e) = write_param(s, v) {
            rosrust::ros_err!("{node}: reconfigure {ns}: {e}");
        } else {
            changed.push(format!("{name} {v}"));
        }
    }
    let before = std::mem::replace(&mut sh.tables, (sh.apply)());
    if !changed.is_empty() {
        let on = if ns.is_empty() { String::new() } else { format!(" ({ns})") };
        rosrust::ros_info!("{node}: reconfigured{on}: {}", changed.join(", "));
    }
    for (k, (old, new)) in before.iter().zip(&sh.tables).enumerate() {
        if k == i || old != new {
            sh.updates[k].send_logged(config(&new.settings, |s| s.value));
        }
    }
    config(&sh.tables[i].settings, |s| s.value)
}

fn write_param(s: &Setting, v: f64) -> Result<()> {
    let name = format!("~{}", s.param);
    let bad = |reason: String| Error::Param { name: name.clone(), reason };
    let p = rosrust::param(&name).ok_or_else(|| bad("not a valid name".into()))?;
    let r = match s.kind {
        Kind::Bool => p.set(&(v != 0.0)),
        Kind::Int => p.set(&(v as i32)),
        Kind::Double => p.set(&v),
    };
    r.map_err(|e| bad(format!("could not be set: {e}")))
}

fn description(t: &Server) -> ConfigDescription {
    let parameters = t
        .settings
        .iter()
        .map(|s| ParamDescription {
            name: s.name.to_string(),
            type_: s.kind.type_name().to_string(),
            level: 0,
            description: s.description.to_string(),
            edit_method: String::new(),
        })
        .collect();
    ConfigDescription {
        groups: vec![Group {
            name: "Default".into(),
            type_: String::new(),
            parameters,
            parent: 0,
            id: 0,
        }],
        max: config(&t.settings, |s| s.max),
        min: config(&t.settings, |s| s.min),
        dflt: config(&t.settings, |s| s.value),
    }
}

/// A Config of every setting, with `value` of each.
fn config(settings: &[Setting], value: impl Fn(&Setting) -> f64) -> Config {
    let mut c = Config {
        groups: vec![GroupState { name: "Default".into(), state: true, id: 0, parent: 0 }],
        ..Default::default()
    };
    for s in settings {
        let (name, v) = (s.name.to_string(), value(s));
        match s.kind {
            Kind::Bool => c.bools.push(BoolParameter { name, value: v != 0.0 }),
            Kind::Int => c.ints.push(IntParameter { name, value: v as i32 }),
            Kind::Double => c.doubles.push(DoubleParameter { name, value: v }),
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use considerate_nav::amcl::AmclParams;
    use considerate_nav::reconfigure::amcl_server;

    #[test]
    fn a_description_and_its_configs_name_every_setting_once_by_type() {
        let server = amcl_server(&AmclParams::pepper());
        let d = description(&server);
        assert_eq!(d.groups.len(), 1);
        assert_eq!(d.groups[0].name, "Default");
        let params = &d.groups[0].parameters;
        assert_eq!(params.len(), server.settings.len());
        let kld = params.iter().find(|p| p.name == "kld_z").unwrap();
        assert_eq!(kld.type_, "double");
        let max = params.iter().find(|p| p.name == "max_particles").unwrap();
        assert_eq!(max.type_, "int");
        // dflt holds the values in force, min and max the ranges
        let value = |c: &Config, n: &str| c.ints.iter().find(|v| v.name == n).map(|v| v.value);
        assert_eq!(
            value(&d.dflt, "max_particles"),
            Some(AmclParams::pepper().max_particles as i32)
        );
        assert_eq!(value(&d.max, "max_particles"), Some(10000));
        let total = d.dflt.bools.len() + d.dflt.ints.len() + d.dflt.doubles.len();
        assert_eq!(total, server.settings.len());
        assert_eq!(d.dflt.groups[0].name, "Default");
        assert!(d.dflt.groups[0].state);
    }
}
