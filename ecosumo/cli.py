"""The ``ecosumo`` command: parses arguments, calls the rooms that do the work, prints. No physics
here, and no checks the rooms do not make themselves (they raise the InputError; the command
names it after its option).

Each command imports the rooms it uses when it runs (``# on use``): ``ecosumo --help``,
``scenario list`` and a refused option answer without loading numpy, pandas, numba or SUMO.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import sys
import textwrap
import threading
from pathlib import Path

from ecosumo import __version__
from ecosumo.engines import ENGINES
from ecosumo.errors import EcosumoError, InputError
from ecosumo.resources import resolve_data, shipped_data, shipped_path

#: advise's and driver report's --price (the default and its source: data/prices.toml).
PRICE_HELP = ("with --routes: your price per kWh (an electric car) or per litre (a combustion "
              "car) for the week's cost; default data/prices.toml's US averages (EIA 2023: 0.16 "
              "USD/kWh, 0.93 USD/L); an electric car's cost is always shown")


def _cmd_run(args: argparse.Namespace) -> int:
    # on use (module docstring); the report room once the workers are starting (below)
    from ecosumo.study.orchestrator import check_out, run_study, start_workers
    from ecosumo.study.scenario import load_scenario

    check_out(args.out)  # before the scenario's traces are read
    if args.replicates is not None and args.replicates < 1:
        raise InputError("--replicates", f"must be at least 1, got {args.replicates}",
                         "give the number of extra driver samples (e.g. 5), or leave the "
                         "option out for a single run")
    given = {"drivers": args.drivers, "engine": args.engine, "replicates": args.replicates,
             "test_drivers": args.test_drivers,
             "compare_emissions": False if args.no_emissions else None}
    scenario = load_scenario(args.scenario)
    try:  # the scenario checks its overrides; the error is named after the option
        scenario = scenario.with_overrides(**given)
    except InputError as exc:
        raise exc.as_option(given) from None
    try:  # the workers start (and import) while this process imports the report and plans
        pool = start_workers(scenario, args.workers, scheduler=args.scheduler)
        with pool or contextlib.nullcontext():
            write_report = None
            if not args.no_report:
                from ecosumo.report.html import write_report
            out = run_study(scenario, args.out, workers=args.workers, resume=args.resume,
                            save_trajectories=args.save_trajectories, progress=not args.quiet,
                            report=write_report, scheduler=args.scheduler,
                            discard_existing=args.discard_existing, pool=pool)
    except InputError as exc:
        raise exc.as_option({"workers": args.workers}) from None
    print(f"results in {out}" + ("" if args.no_report else f"; report: {out / 'report.html'}"))
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.report.html import write_report

    path = write_report(Path(args.dir))
    print(f"report: {path}")
    return 0


def _cmd_advise(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.personal.advise import PARAMETERS, advise, check_slack
    from ecosumo.personal.driver import driver_from_options

    check_slack(args.time_slack_s)  # before anything is read
    if args.routes is not None:
        return _advise_routes(args)
    if args.dir is None:
        raise InputError("advise", "no study and no routes", "give a results folder (ecosumo "
                         "advise RESULTS --driver P.json) or your routes (ecosumo advise "
                         "--driver P.json --routes TRACE ... --vehicle NAME)")
    for given, option in ((args.vehicle, "--vehicle"), (args.plausible, "--plausible"),
                          (args.engine, "--engine"), (args.trip, "--trip"),
                          (args.price, "--price"), (args.currency, "--currency")):
        if given is not None:
            raise InputError(option, "applies to --routes only", "a study's advice uses the "
                             "study's vehicles and engine")
    driver = driver_from_options(args.driver, args.a, args.b, args.T, args.s0)
    advice = advise(args.dir, driver, change=tuple(args.change or PARAMETERS),
                    time_slack_s=args.time_slack_s, verify=not args.no_verify,
                    progress=not args.json)
    print(json.dumps(advice.to_dict(), indent=2) if args.json else str(advice))
    return 0


def _advise_routes(args: argparse.Namespace) -> int:
    """``advise --routes``: the answer on the driver's own routes, simulated (issue 19)."""
    # on use (module docstring)
    from ecosumo.drivers import PARAMETERS
    from ecosumo.personal.commute import advise_routes, read_routes
    from ecosumo.personal.plausible import DEFAULT_COUNT
    from ecosumo.personal.profile import read_profile

    if args.dir is not None:
        raise InputError(f"advise {args.dir}", "a results folder and --routes given together",
                         "give one: a study's routes (RESULTS) or your own (--routes)")
    if args.no_verify:
        raise InputError("--no-verify", "does not exist for --routes: the answer on your "
                         "routes is always simulated", "leave it out")
    if args.vehicle is None:
        raise InputError("--vehicle", "missing: the routes' fuel is your car's",
                         "name a vehicle of `ecosumo vehicle list`, e.g. --vehicle accord_table2")
    typed = {"a_m_s2": args.a, "b_m_s2": args.b, "T_s": args.T, "s0_m": args.s0}
    given = [k for k, v in typed.items() if v is not None]
    if args.driver is not None:
        if given:
            raise InputError("--driver", f"given together with {', '.join(given)}",
                             "give a profile or the four values --a --b --T --s0, not both")
        driver = read_profile(args.driver)
    elif len(given) == 4:
        driver = typed
    else:
        raise InputError("advise", "no driver", "give --driver PROFILE.json (from 'ecosumo "
                         "driver fit'), or all of --a --b --T --s0")
    routes = read_routes(args.routes, trip=args.trip)
    answer = advise_routes(driver, routes, args.vehicle, change=tuple(args.change or PARAMETERS),
                           time_slack_s=args.time_slack_s,
                           plausible=args.plausible or DEFAULT_COUNT,
                           engine=args.engine or "fast", progress=not args.json,
                           price=args.price, currency=args.currency)
    print(json.dumps(answer.to_dict(), indent=2) if args.json else answer.text())
    return 0


def _cmd_traces_show(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from matplotlib.backend_bases import FigureCanvasBase

    from ecosumo.study.preflight import show_traces
    from ecosumo.traces.summary import check_figure_path, plot_traces

    if args.plot:  # a bad path fails before the traces are read
        check_figure_path(args.plot, FigureCanvasBase.get_supported_filetypes())
    traces, rows, repairs = show_traces(resolve_data(args.path), trip=args.trip)  # scenario check's checks
    if repairs:
        print(f"ecosumo: {repairs}", file=sys.stderr)
    if args.json:
        print(json.dumps({"trips": rows}, indent=2, default=str))
    else:
        keys = ["trip", "start", "duration_s", "distance_m", "max_speed_m_s", "mean_speed_m_s",
                "stops", "repaired_gaps"]
        print("  ".join(f"{k:>14}" for k in keys))
        for row in rows:
            print("  ".join(f"{_fmt(row.get(k)):>14}" for k in keys))
    if args.plot:
        plot_traces(traces, args.plot)
        print(f"plot: {args.plot}", file=sys.stderr)
    return 0


def _fmt(value) -> str:
    if isinstance(value, float):
        return f"{value:.1f}"
    return str(value)


def _cmd_vehicle_calibrate(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.errors import option
    from ecosumo.validation.fuel_check import VEHICLE_FIELDS
    from ecosumo.vehicles.catalog import check_plausible
    from ecosumo.vehicles.epa import calibrate, calibration_to_dict

    data = {k: getattr(args, k) for k in VEHICLE_FIELDS}
    if args.from_log:
        return _vehicle_calibrate_from_log(args, data)
    for given, flag in ((args.name, "--name"), (args.base, "--base"),
                        (args.fill_up_l, "--fill-up-l"), (args.split, "--split")):
        if given is not None:
            raise InputError(flag, "applies to --from-log only", "give the car's logs with "
                             "--from-log LOG [LOG ...]")
    missing = [option(k) for k, v in data.items() if v is None]
    if missing:
        raise InputError("vehicle calibrate", f"missing {', '.join(missing)}", "give all of the "
                         "vehicle's data and label mpg, or fit the car to its fuel logs with "
                         "--from-log LOG [LOG ...] --name NAME [--base VEHICLE]")
    check_plausible(data, option)
    try:
        cal = calibrate(**data)
    except InputError as exc:  # "calibrate(mass_kg)": name the option
        raise exc.as_option(data) from None
    d = calibration_to_dict(cal)
    if args.json:
        print(json.dumps(d, indent=2, default=float))
    else:
        for k, v in d.items():
            print(f"{k:>32}  {v:.6g}" if isinstance(v, float) else f"{k:>32}  {v}")
    return 0


def _vehicle_calibrate_from_log(args: argparse.Namespace, data: dict) -> int:
    """``vehicle calibrate --from-log``: the car fitted to its own fuel (issue 21)."""
    # on use (module docstring)
    from ecosumo.validation.car_model import calibrate_from_logs
    from ecosumo.validation.fuel_check import resolve_vehicle

    if args.name is None:
        raise InputError("--name", "missing: the name your car gets in your catalogue",
                         "e.g. --name my_golf")
    base = resolve_vehicle(args.base, **data)
    if base.is_electric:  # a battery log: the electric model's efficiencies (energy_check)
        from ecosumo.validation.energy_check import calibrate_electric_from_logs

        for given, flag in ((args.fill_up_l, "--fill-up-l"), (args.classes, "--classes")):
            if given is not None:
                raise InputError(flag, "does not apply to an electric car's battery logs",
                                 "the fit keeps the base vehicle's data and fits eta_drive, "
                                 "eta_regen and the auxiliary power")
        done = calibrate_electric_from_logs([resolve_data(p) for p in args.from_log], args.name,
                                            base, split=args.split or 1,
                                            bootstrap=args.bootstrap, save=not args.no_save)
        print(json.dumps(done.to_dict(), indent=2, default=float) if args.json else done.text())
        return 0
    done = calibrate_from_logs([resolve_data(p) for p in args.from_log], args.name, base, mass_kg=args.mass_kg,
                               split=args.split or 1, fill_up_l=args.fill_up_l,
                               classes=args.classes, bootstrap=args.bootstrap,
                               save=not args.no_save)
    print(json.dumps(done.to_dict(), indent=2, default=float) if args.json else done.text())
    return 0


def _cmd_vehicle_list(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.vehicles.catalog import load_vehicles, user_vehicles_path

    vehicles = load_vehicles(args.file)
    rows = [{"name": name, "mass_kg": v.mass_kg, "alpha0": v.alpha0, "alpha1": v.alpha1,
             "alpha2": v.alpha2, "electric": dataclasses.asdict(v.electric) if v.is_electric
             else None, "coefficients_from": v.coefficients_from,
             "catalogue": v.catalogue, "file": v.source_file,
             "description": getattr(v, "description", "")}
            for name, v in vehicles.items()]
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        for r in rows:
            e = r["electric"]
            model = (f"a0={r['alpha0']:.5g}  a1={r['alpha1']:.5g}  a2={r['alpha2']:.3g}"
                     if e is None else f"eta_drive={e['drive_efficiency']:.3f}  "
                     f"eta_regen={e['regen_efficiency']:.3f}  aux={e['aux_power_kw']:g} kW")
            print(f"{r['name']:>16}  {r['mass_kg']:7.0f} kg  {model}  {r['catalogue']:>7}  "
                  f"{r['description']}")
        if args.file is None:
            print(f"shipped: the package's data/vehicles.toml; user: {user_vehicles_path()} "
                  "(ECOSUMO_HOME/vehicles.toml; ecosumo vehicle calibrate --from-log writes it)")
    return 0


def _cmd_vehicle_mpg(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.vehicles.epa import mpg_table
    from ecosumo.vehicles.catalog import load_vehicles

    rows = mpg_table(load_vehicles(args.file))
    if args.json:
        print(json.dumps(rows, indent=2, default=float))
    else:
        for group in (False, True):  # combustion cars, then electric ones (other columns)
            table = [r for r in rows if any(k.endswith("_mpge") for k in r) == group]
            if not table:
                continue
            keys = list(table[0])
            print("  ".join(f"{k:>14}" for k in keys))
            for r in table:
                print("  ".join(f"{_fmt(r[k]):>14}" for k in keys))
    return 0


def _cmd_fuel_check(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.validation.car_model import fill_up_check, format_fill_up, load_trips
    from ecosumo.validation.fuel_check import (VEHICLE_FIELDS, format_table, fuel_check,
                                               resolve_vehicle)

    vehicle = resolve_vehicle(args.vehicle, **{k: getattr(args, k) for k in VEHICLE_FIELDS})
    if vehicle.is_electric:  # a battery log through the electric model
        return _energy_check(args, vehicle)
    if args.fill_up_l is not None:  # one total for all the tracks
        trips = load_trips([resolve_data(t) for t in args.track], vehicle, args.step_s,
                           require_fuel=False)
        total = fill_up_check(trips, vehicle, args.fill_up_l, classes=args.classes,
                              backend=args.backend)
        print(json.dumps(total.to_dict(), indent=2, default=float) if args.json
              else format_fill_up(total))
        return 0
    checks = [fuel_check(resolve_data(t), vehicle, classes=args.classes, step_s=args.step_s,
                         backend=args.backend) for t in args.track]
    if args.json:
        out = [c.to_dict(series=args.series) for c in checks]
        print(json.dumps(out[0] if len(out) == 1 else out, indent=2, default=float))
    else:
        print("\n\n".join(format_table(c) for c in checks))
    return 0


def _energy_check(args: argparse.Namespace, vehicle) -> int:
    # on use (module docstring)
    from ecosumo.validation.energy_check import energy_check, format_energy_table

    for given, flag in ((args.fill_up_l, "--fill-up-l"), (args.classes, "--classes")):
        if given is not None:
            raise InputError(flag, "does not apply to an electric car's battery log",
                             "give the log (time_s, speed_m_s, battery_power_kw or energy_kwh)")
    checks = [energy_check(resolve_data(t), vehicle, step_s=args.step_s) for t in args.track]
    if args.json:
        out = [c.to_dict(series=args.series) for c in checks]
        print(json.dumps(out[0] if len(out) == 1 else out, indent=2, default=float))
    else:
        print("\n\n".join(format_energy_table(c) for c in checks))
    return 0


def _cmd_scenario_check(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.study.preflight import study_facts
    from ecosumo.study.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    facts = study_facts(scenario)  # the checks `run` makes before simulating
    for line in facts["messages"] + [f"warning: {w}" for w in facts["warnings"]]:
        print(f"ecosumo: {line}", file=sys.stderr)
    print(json.dumps(scenario.to_dict(), indent=2, default=str, allow_nan=False))
    return 0


def _cmd_scenario_list(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.resources import shipped_scenarios
    from ecosumo.study.scenario import load_scenario

    for name, path in shipped_scenarios().items():
        sc = load_scenario(path, check_traces=False)
        print(f"{name:8s} {sc.name}: {sc.drivers} drivers, {len(sc.traffic)} traffic x "
              f"{len(sc.vehicles)} vehicles ({path})")
    return 0


def _cmd_scenario_nets(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.study.scenario import load_scenario
    from ecosumo.study.simulate import build_networks

    for path in build_networks(load_scenario(args.scenario)):
        print(path)
    return 0


def _cmd_data_list(args: argparse.Namespace) -> int:
    rows = [{"name": name, "file": "data/" + d["relative"], "what": d["what"],
             "licence": d["licence"]} for name, d in shipped_data().items()]
    if args.json:
        print(json.dumps(rows, indent=2, ensure_ascii=False))
    else:
        for r in rows:
            print(f"{r['name']}\n    {r['what']}\n    {r['file']}; licence: {r['licence']}")
    return 0


def _cmd_data_path(args: argparse.Namespace) -> int:
    path = shipped_path(args.name)
    if path is None:
        raise InputError(args.name, "not a shipped data file",
                         "`ecosumo data list` shows the names, e.g. udds.csv")
    print(path.resolve())
    return 0


def _cmd_driver_fit(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.personal.fit import fit_file
    from ecosumo.personal.fit_text import format_fit
    from ecosumo.atomic import output_path

    if args.out:  # a bad --out fails before the fit, not after it
        output_path(args.out, "profile")
    profile = fit_file(resolve_data(args.data), follower=args.follower, progress=not args.json,
                       sort_time=args.sort_time)
    if args.out:
        profile.write(args.out)
    if args.json:
        print(json.dumps(profile.to_dict(), indent=2))
    else:
        print(format_fit(profile))
        if args.out:
            print(f"profile: {args.out}")
    return 0


def _cmd_driver_export(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.errors import InputError
    from ecosumo.personal.export import export_population, export_profile

    if (args.profile is None) == (args.population is None):
        raise InputError("driver export", "give either PROFILE.json or --population RESULTS "
                         "(not both)")
    if args.profile is not None:
        path = export_profile(args.profile, args.sumo_vtype, vtype_id=args.id)
    else:
        path = export_population(args.population, args.sumo_vtype, dist_id=args.id)
    print(f"SUMO vType file: {path}")
    return 0


def _cmd_driver_report(args: argparse.Namespace) -> int:
    # on use (module docstring)
    from ecosumo.atomic import output_path
    from ecosumo.drivers import PARAMETERS
    from ecosumo.personal.advise import check_slack
    from ecosumo.personal.commute import advise_routes, read_routes
    from ecosumo.personal.page import write_commute_page, write_page
    from ecosumo.personal.plausible import DEFAULT_COUNT
    from ecosumo.personal.profile import read_profile

    check_slack(args.time_slack_s)
    if (args.results is None) == (args.routes is None):
        raise InputError("driver report", "give a study's results folder or your own --routes "
                         "(one of them)", "e.g. ecosumo driver report me.json --routes week "
                         "--vehicle accord_table2")
    if args.routes is None:
        path = write_page(args.profile, args.results, args.out, time_slack_s=args.time_slack_s)
    else:
        if args.vehicle is None:
            raise InputError("--vehicle", "missing: the routes' fuel is your car's",
                             "name a vehicle of `ecosumo vehicle list`")
        profile = read_profile(args.profile)
        output_path(args.out if args.out else Path(args.profile).with_suffix(".html"), "page")
        answer = advise_routes(profile, read_routes(args.routes, trip=args.trip), args.vehicle,
                               change=tuple(args.change or PARAMETERS),
                               time_slack_s=args.time_slack_s,
                               plausible=args.plausible or DEFAULT_COUNT, progress=True,
                               price=args.price, currency=args.currency)
        for line in (*answer.flags, *answer.notes):  # what the page says, the terminal says
            print(f"ecosumo: {line}", file=sys.stderr)
        path = write_commute_page(args.profile, answer, args.out)
    print(f"page: {path}")
    return 0


#: A vehicle's physical data and label mpg, as `vehicle calibrate` and `fuel check` take them
#: (fuel check's VEHICLE_FIELDS, as options), each with its meaning and unit for --help.
VEHICLE_DATA_FLAGS = (
    ("--mass-kg", float, "vehicle mass m [kg]"),
    ("--drag-coefficient", float, "aerodynamic drag coefficient C_D [-]"),
    ("--frontal-area-m2", float, "frontal area A_f [m^2]"),
    ("--cylinders", int, "number of engine cylinders [-]"),
    ("--displacement-l", float, "engine displacement [L]"),
    ("--city-mpg", float, "EPA label (window sticker) city fuel economy [US mpg]"),
    ("--highway-mpg", float, "EPA label (window sticker) highway fuel economy [US mpg]"))

def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="ecosumo", description="Driving style and fuel economy over real commute traffic, "
        "simulated with SUMO (Ma & Wang's study and beyond).")
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="run a scenario: simulate, analyse, report")
    run.add_argument("scenario", help="scenario TOML file, or a shipped scenario by name (ecosumo scenario list)")
    run.add_argument("--out", required=True, help="results folder")
    run.add_argument("--drivers", type=int, help="number of drivers (overrides the scenario)")
    run.add_argument("--test-drivers", type=int, help="size of the eq. (22) test population")
    run.add_argument("--workers", type=int, help="worker processes (default: the scenario's; 0: one per core)")
    run.add_argument("--engine", choices=ENGINES, help="simulation engine (default: scenario)")
    run.add_argument("--scheduler", metavar="ADDRESS",
                     help="run the batches on a Dask cluster (tcp://host:8786; shared file system, "
                     "workers with --nthreads 1)")
    run.add_argument("--save-trajectories", action="store_true",
                     help="also write trajectories/<traffic>.npz with every driver's motion")
    run.add_argument("--resume", action="store_true", help="continue an interrupted run in --out")
    run.add_argument("--discard-existing", action="store_true",
                     help="delete whatever results --out holds and start over")
    run.add_argument("--no-report", action="store_true", help="skip the HTML report")
    run.add_argument("--no-emissions", action="store_true",
                     help="skip the comparison with SUMO's emission models")
    run.add_argument("--replicates", type=int, metavar="K",
                     help="also run K independent driver samples (seeds from the scenario's) "
                     "into OUT/replicates/rK and tabulate their spread (tables/replicates.csv)")
    run.add_argument("--quiet", action="store_true", help="no progress bars")
    run.set_defaults(func=_cmd_run)

    adv = sub.add_parser("advise", help="what one driver would save by changing style: on a "
                         "study's routes (RESULTS) or on their own (--routes)",
                         epilog="examples:\n"
                         "  ecosumo advise results/quick --driver me.json\n"
                         "  ecosumo advise --driver me.json --routes week --vehicle accord_table2",
                         formatter_class=argparse.RawDescriptionHelpFormatter)
    adv.add_argument("dir", nargs="?", help="a finished results folder (its routes, its GPRs); "
                     "leave out with --routes")
    adv.add_argument("--routes", nargs="+", metavar="TRACE",
                     help="your own routes, simulated: trace files (GPX, enviroCar, logger or "
                     "cycle CSV, a CMAP folder with --trip), NAME=TRACE to group days of one "
                     "route, or a scenario (file or shipped name) whose traffic are the days")
    adv.add_argument("--vehicle", help="with --routes: your car, from `ecosumo vehicle list`")
    adv.add_argument("--plausible", type=int, metavar="K",
                     help="with --routes: plausible drivers your record allows (default 100)")
    adv.add_argument("--engine", choices=ENGINES,
                     help="with --routes: fast (default; SUMO's IDM step for step) or sumo "
                     "(re-runs the final drivers in libsumo and checks they agree)")
    adv.add_argument("--trip", help="with --routes: the trip of a multi-trip trace (N, "
                     "or a date)")
    adv.add_argument("--driver", metavar="PROFILE.json", help="the driver's profile "
                     "(ecosumo driver fit); or type the values with --a --b --T --s0")
    adv.add_argument("--a", type=float, help="max. acceleration [m/s^2]")
    adv.add_argument("--b", type=float, help="desired deceleration [m/s^2]")
    adv.add_argument("--T", type=float, help="time headway [s]")
    adv.add_argument("--s0", type=float, help="jam distance [m]")
    adv.add_argument("--change", nargs="+", metavar="PARAM",
                     help="parameters the driver would change (a_m_s2 b_m_s2 T_s s0_m; default all)")
    adv.add_argument("--time-slack-s", type=float, default=0.0,
                     help="how much longer [s] the advised trip may take, 0 or more (default 0)")
    adv.add_argument("--no-verify", action="store_true",
                     help="a study's advice without simulating it (prediction only, labelled "
                     "unverified); not with --routes")
    adv.add_argument("--price", type=float, help=PRICE_HELP)
    adv.add_argument("--currency", help="with --price: its currency (default USD)")
    adv.add_argument("--json", action="store_true", help="print the answer as JSON")
    adv.set_defaults(func=_cmd_advise)

    rep = sub.add_parser("report", help="(re)write DIR/report.html from a results folder")
    rep.add_argument("dir", help="a complete results folder (ecosumo run ... --out DIR)")
    rep.set_defaults(func=_cmd_report)

    traces = sub.add_parser("traces", help="inspect traces").add_subparsers(dest="traces_cmd", required=True)
    show = traces.add_parser("show", help="per-trip summary of a trace file or folder")
    show.add_argument("path", help="EPA cycle CSV, CMAP folder / trips.csv / day file, GPX, "
                      "barefoot JSON or enviroCar GeoJSON")
    show.add_argument("--trip", type=int, help="only trip N (1-based, in time order)")
    show.add_argument("--json", action="store_true", help='print {"trips": [...]} as JSON')
    show.add_argument("--plot", metavar="OUT.png", help="draw speed-time and speed-distance")
    show.set_defaults(func=_cmd_traces_show)

    veh = sub.add_parser("vehicle", help="vehicles and fuel-model calibration").add_subparsers(
        dest="vehicle_cmd", required=True)
    cal = veh.add_parser("calibrate", help="VT-CPFM-1 coefficients from physical data and EPA "
                         "mpg, or fitted to your car's own fuel logs (--from-log)")
    for flag, typ, meaning in VEHICLE_DATA_FLAGS:
        cal.add_argument(flag, type=typ, help=meaning + " (all seven without --from-log; with "
                         "it they change --base, and --mass-kg fixes the mass)")
    cal.add_argument("--from-log", nargs="+", metavar="LOG",
                     help="fit to measured fuel: fuel log CSVs (time_s,speed_m_s,fuel_rate_l_h "
                     "or maf_g_s) or enviroCar tracks, one trip each")
    cal.add_argument("--name", help="with --from-log: your car's name in your catalogue")
    cal.add_argument("--base", help="with --from-log: the vehicle whose C_D, area and label "
                     "model the fit starts from (ecosumo vehicle list, or FILE.toml[:NAME])")
    cal.add_argument("--fill-up-l", type=float, help="with --from-log: litres put in the tank "
                     "after these trips [L]; the base model is scaled to it")
    cal.add_argument("--split", type=int, help="with --from-log: cut each log into N parts of "
                     "equal duration, each a trip of the left-out check [parts]")
    cal.add_argument("--classes", nargs="*", metavar="CLASS",
                     help="with --from-log: SUMO classes to rank (default: the base's)")
    cal.add_argument("--bootstrap", type=int, default=200,
                     help="with --from-log: resamples of the 95 %% intervals [resamples]")
    cal.add_argument("--no-save", action="store_true",
                     help="with --from-log: show the fit, do not save it")
    cal.add_argument("--json", action="store_true",
                     help="print the coefficients and the calibration's facts as JSON (with "
                     "--from-log: the fit, the left-out check, where it was saved)")
    cal.set_defaults(func=_cmd_vehicle_calibrate)
    lst = veh.add_parser("list", help="the vehicles of the catalogue (shipped and yours)")
    lst.add_argument("--file", help="another vehicles TOML file")
    lst.add_argument("--json", action="store_true",
                     help="print [{name, mass_kg, alpha0, alpha1, alpha2, coefficients_from, "
                     "catalogue, file, description}] as JSON")
    lst.set_defaults(func=_cmd_vehicle_list)
    mpg = veh.add_parser("mpg", help="each vehicle's mpg on UDDS, HWFET, US06 and NYCC")
    mpg.add_argument("--file", help="another vehicles TOML file")
    mpg.add_argument("--json", action="store_true", help="print one row per vehicle as JSON")
    mpg.set_defaults(func=_cmd_vehicle_mpg)

    fuel = sub.add_parser("fuel", help="fuel models against measured fuel").add_subparsers(
        dest="fuel_cmd", required=True)
    fchk = fuel.add_parser("check", help="drive an enviroCar track's measured speed through "
                           "VT-CPFM-1 and SUMO's models; compare with its consumption")
    fchk.add_argument("track", nargs="+", help="enviroCar track (.geojson), or a shipped one's "
                      "name: bremen_2020-03-25_envirocar.geojson; or a fuel log "
                      "CSV time_s,speed_m_s,fuel_rate_l_h (or maf_g_s); several: one check each")
    fchk.add_argument("--fill-up-l", type=float, help="litres put in the tank after these "
                      "trips [L]: every model's total over them against it")
    fchk.add_argument("--vehicle", help="catalogue name (ecosumo vehicle list), or FILE.toml"
                      "[:NAME]; the options below change its data (and recalibrate)")
    for flag, typ, meaning in VEHICLE_DATA_FLAGS:
        fchk.add_argument(flag, type=typ, help=meaning)
    fchk.add_argument("--classes", nargs="*", metavar="CLASS",
                      help="SUMO emission classes (default: the vehicle's; none: paper only)")
    fchk.add_argument("--backend", choices=("auto", "sumo"), default="auto",
                      help="SUMO models natively (auto, bit-identical) or replayed in libsumo")
    fchk.add_argument("--step-s", type=float, default=0.1, help="profile step [s] (default 0.1)")
    fchk.add_argument("--json", action="store_true",
                      help="print each model's trip fuel, error against the reference and R² "
                      "as JSON")
    fchk.add_argument("--series", action="store_true", help="with --json: per-sample l/h too")
    fchk.set_defaults(func=_cmd_fuel_check)

    scen = sub.add_parser("scenario", help="scenario files").add_subparsers(dest="scenario_cmd", required=True)
    chk = scen.add_parser("check", help="validate a scenario and print it resolved")
    chk.add_argument("scenario", help="scenario TOML file, or a shipped scenario by name "
                     "(ecosumo scenario list)")
    chk.set_defaults(func=_cmd_scenario_check)
    sl = scen.add_parser("list", help="the shipped scenarios (run them by name: ecosumo run quick ...)")
    sl.set_defaults(func=_cmd_scenario_list)
    nets = scen.add_parser("nets", help="build (or find) every SUMO network the scenario needs")
    nets.add_argument("scenario", help="scenario TOML file, or a shipped scenario by name "
                      "(ecosumo scenario list)")
    nets.set_defaults(func=_cmd_scenario_nets)

    data = sub.add_parser("data", help="the shipped data files: list them, find one").add_subparsers(
        dest="data_cmd", required=True)
    dlst = data.add_parser("list", help="every shipped data file: its name, what it is, its licence")
    dlst.add_argument("--json", action="store_true",
                      help="print [{name, file, what, licence}, ...] as JSON")
    dlst.set_defaults(func=_cmd_data_list)
    dpath = data.add_parser("path", help="the installed path of a shipped data file "
                            "(any command also takes the name itself)")
    dpath.add_argument("name", help="a name from `ecosumo data list`, e.g. udds.csv")
    dpath.set_defaults(func=_cmd_data_path)

    drv = sub.add_parser("driver", help="one driver's own data: fit, report, export").add_subparsers(
        dest="driver_cmd", required=True)
    dfit = drv.add_parser("fit", help="fit IDM a, b, T, s0, v0 to car-following data (gap, "
                          "speeds) or a speed-only trace")
    dfit.add_argument("data", help="CSV time_s,speed_m_s,leader_speed_m_s,gap_m; a JRC OpenACC "
                      "CSV; or a speed-only trace (GPX, CMAP logger, cycle CSV)")
    dfit.add_argument("--follower", help="OpenACC: which car is the driver (e.g. 3; default: "
                      "the list of usable followers is printed)")
    dfit.add_argument("--sort-time", action="store_true", help="car-following data: sort rows "
                      "whose time stamps are out of order and drop repeated time stamps (the "
                      "first row kept), with a note; without it such a file is refused")
    dfit.add_argument("--json", action="store_true", help="print the profile JSON")
    dfit.add_argument("--out", metavar="PROFILE.json", help="write the profile here")
    dfit.set_defaults(func=_cmd_driver_fit)
    dexp = drv.add_parser("export", help="a fitted driver (or a study's drivers) as SUMO vTypes")
    dexp.add_argument("profile", nargs="?", help="a profile JSON from `ecosumo driver fit`")
    dexp.add_argument("--population", metavar="RESULTS",
                      help="a results folder: its drivers as a SUMO vTypeDistribution")
    dexp.add_argument("--sumo-vtype", required=True, metavar="FILE.xml", help="output file")
    dexp.add_argument("--id", help="vType / vTypeDistribution id (default from the input)")
    dexp.set_defaults(func=_cmd_driver_export)
    drep = drv.add_parser("report", help="the driver's own HTML page: fit, parameters against "
                          "the study's drivers, fuel per route, advice checked by simulation")
    drep.add_argument("profile", help="a profile JSON from `ecosumo driver fit`")
    drep.add_argument("results", nargs="?", help="a complete results folder (ecosumo run); "
                      "or give --routes")
    drep.add_argument("--routes", nargs="+", metavar="TRACE",
                      help="your own routes instead of a study's (as `advise --routes`): the "
                      "page leads with the answer on them")
    drep.add_argument("--vehicle", help="with --routes: your car, from `ecosumo vehicle list`")
    drep.add_argument("--plausible", type=int, metavar="K",
                      help="with --routes: plausible drivers your record allows (default 100)")
    drep.add_argument("--change", nargs="+", metavar="PARAM",
                      help="with --routes: the parameters you would change (default all)")
    drep.add_argument("--trip", help="with --routes: the trip of a multi-trip trace")
    drep.add_argument("--price", type=float, help=PRICE_HELP)
    drep.add_argument("--currency", help="with --price: its currency (default USD)")
    drep.add_argument("--out", metavar="PAGE.html", help="default: the profile's name, .html")
    drep.add_argument("--time-slack-s", type=float, default=0.0,
                      help="how much longer [s] the advised trip may take, 0 or more (default 0)")
    drep.set_defaults(func=_cmd_driver_report)
    _add_examples(parser)
    return parser


#: One or two examples per command, shown at the end of its --help (each is parsed by
#: tests/test_cli.py, so none can name an option the command no longer has).
EXAMPLES = {
    "run": ["ecosumo run quick --out results/quick",
            "ecosumo run paper --out results/paper --engine fast --replicates 3"],
    "advise": ["ecosumo advise results/quick --driver results/me.json",
               "ecosumo advise results/quick --a 1.2 --b 2 --T 1.0 --s0 2 --time-slack-s 5"],
    "report": ["ecosumo report results/quick"],
    "traces show": ["ecosumo traces show cmap_4107032_1 --trip 2",
                    "ecosumo traces show udds.csv --json --plot results/udds.png"],
    "vehicle calibrate": ["ecosumo vehicle calibrate --mass-kg 1453 --drag-coefficient 0.3 "
                          "--frontal-area-m2 2.32 --cylinders 4 --displacement-l 2.354 "
                          "--city-mpg 22 --highway-mpg 31"],
    "vehicle list": ["ecosumo vehicle list", "ecosumo vehicle list --file my_vehicles.toml --json"],
    "vehicle mpg": ["ecosumo vehicle mpg --json"],
    "fuel check": ["ecosumo fuel check bremen_2020-03-25_envirocar.geojson --vehicle caliber",
                   "ecosumo fuel check bremen_2020-03-25_envirocar.geojson --vehicle caliber "
                   "--city-mpg 24 --json"],
    "scenario check": ["ecosumo scenario check quick", "ecosumo scenario check my_study.toml"],
    "scenario list": ["ecosumo scenario list"],
    "scenario nets": ["ecosumo scenario nets paper"],
    "data list": ["ecosumo data list", "ecosumo data list --json"],
    "data path": ["ecosumo data path udds.csv", "ecosumo data path cmap_4107032_1"],
    "driver fit": ["ecosumo driver fit openacc_zalazone_2019-10-09_human_handling_part40.csv "
                   "--follower 5 --out results/me.json",
                   "ecosumo driver fit my_gaps.csv --json"],
    "driver export": ["ecosumo driver export results/me.json --sumo-vtype results/me.vtype.xml",
                      "ecosumo driver export --population results/quick --sumo-vtype "
                      "results/drivers.xml"],
    "driver report": ["ecosumo driver report results/me.json results/quick "
                      "--out results/me.html"],
}


def subcommands(parser: argparse.ArgumentParser, path: tuple[str, ...] = ()):
    """Every runnable command's words and parser: (("driver", "fit"), its parser), ..."""
    groups = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    if not groups:
        yield path, parser
        return
    for name, child in groups[0].choices.items():
        yield from subcommands(child, path + (name,))


def _add_examples(parser: argparse.ArgumentParser) -> None:
    """Each command's --help ends with its examples; ``ecosumo --help`` lists every command."""
    lines = []
    for path, child in subcommands(parser):
        name = " ".join(path)
        examples = EXAMPLES[name]  # a new command without examples fails here, and in the tests
        child.formatter_class = argparse.RawDescriptionHelpFormatter
        child.epilog = ("example:" if len(examples) == 1 else "examples:") + "".join(
            f"\n  {e}" for e in examples)
        lines.append(textwrap.fill(_help_of(parser, path), width=100,
                                   initial_indent=f"  ecosumo {name:18s} ",
                                   subsequent_indent=" " * 29))
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.epilog = ("commands:\n" + "\n".join(lines) + "\n\n`ecosumo COMMAND --help` "
                     "shows a command's options and examples;\nstart with "
                     "`ecosumo run quick --out results/quick`.")


def _help_of(parser: argparse.ArgumentParser, path: tuple[str, ...]) -> str:
    """The help line a command was added with (argparse keeps it on its subparsers' choices)."""
    for word in path:
        group = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
        action = next(c for c in group._choices_actions if c.dest == word)
        parser = group.choices[word]
    return action.help or ""


def main(argv: list[str] | None = None) -> int:
    """Run one command; the exit code says how it ended (ecosumo.errors: 0 ok, 1 failed,
    2 bad input, 130 Ctrl-C, 143 SIGTERM). No traceback reaches the user unless
    ECOSUMO_TRACEBACK=1 is set. Interrupted, the program (``argv`` None) exits at once
    (``pool.end_now``), without the interpreter shutdown that can block on the pools."""
    # on use (module docstring)
    import os
    import signal

    from ecosumo.errors import Interrupted, Terminated, describe, exit_code

    parser = build_parser()
    args = parser.parse_args(argv)

    def _terminate(signum, frame):
        raise Terminated()

    main_thread = threading.current_thread() is threading.main_thread()
    if main_thread:
        old_handler = signal.signal(signal.SIGTERM, _terminate)  # `timeout`, schedulers
    try:
        code = args.func(args)
        if argv is None and threading.active_count() == 1:  # the program, done: every output
            _end_program(code)  # written (atomically) and closed, no thread left to join
        return code
    except BrokenPipeError:  # output piped into e.g. head, which stopped reading
        sys.stderr.close()
        return 0
    except (Exception, KeyboardInterrupt) as exc:
        if os.environ.get("ECOSUMO_TRACEBACK") and not isinstance(exc, EcosumoError):
            import traceback  # only when a developer asks for it

            traceback.print_exc()
        if isinstance(exc, KeyboardInterrupt):
            print("ecosumo: interrupted" + (" (SIGTERM)" if isinstance(exc, Terminated) else ""),
                  file=sys.stderr)
        elif isinstance(exc, Interrupted):  # a run that recorded it: says how to resume
            print(f"ecosumo: {exc}", file=sys.stderr)
        else:
            print(f"ecosumo: error: {describe(exc)}", file=sys.stderr)
        if argv is None and isinstance(exc, (KeyboardInterrupt, Interrupted)):
            from ecosumo.study.pool import end_now  # the program itself (not a caller's
            end_now(exit_code(exc))                 # main([...])): its exit cannot hang
        return exit_code(exc)
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, old_handler)


def _end_program(code) -> None:
    """Exit with ``code`` once a command has ended: streams flushed and the ``atexit`` handlers
    run, but without the interpreter's teardown of every module and object (~0.45 s at the end
    of ``ecosumo run``, serial, after the last output; issue 22). Only where nothing is left to
    write or join: every output is written atomically and closed inside its command, the
    study's workers are terminated and their pool's threads joined (``WorkerPool.close``;
    ``multiprocessing``'s own handler reaps the processes), and this is the only thread (the
    interpreter's exit would first run the threads' exit hooks, such as
    ``concurrent.futures``' join of a pool's manager thread, which this skips)."""
    import atexit
    import os

    code = 0 if code is None else code if isinstance(code, int) else 1
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # closed, or a broken pipe
            pass
    atexit._run_exitfuncs()  # noqa: SLF001 (what Python's own exit would run first)
    os._exit(code)


if __name__ == "__main__":
    sys.exit(main())
