"""gaitopt.plot, gaitopt.report and gaitopt.view: the figures, the report page and the walk
viewer as library calls (the same functions as gaitopt plot, report and view)."""

import os

import pytest

import gaitopt

FAST = {'sim.step_time': '0.1', 'sim.settle_time': '0.1'}


def small_gait_campaign(out):
    problem = gaitopt.GaitProblem(**FAST)
    return gaitopt.compare(['random', 'cmaes'], problem, 10, 2, out)


def test_plot_report_and_view_write_what_the_commands_write(tmp_path):
    campaign = str(tmp_path / 'c')
    small_gait_campaign(campaign)
    gaitopt.plot(campaign)
    for png in ('convergence.png', 'final.png', 'ecdf.png'):
        with open(os.path.join(campaign, png), 'rb') as f:
            assert f.read(8) == b'\x89PNG\r\n\x1a\n'
    report = gaitopt.report(campaign, out=str(tmp_path / 'rep'))
    assert report['page'] == str(tmp_path / 'rep' / 'index.html')
    page = open(report['page'], encoding='utf-8').read()
    assert report['best_optimizer'] in page and len(page) == report['bytes']
    assert report['walk'] and '<div id="gaitopt-viewer">' in page and 'gaitopt-report-data' in page
    assert os.path.isfile(tmp_path / 'rep' / 'best' / 'replay.json')
    assert os.path.isfile(tmp_path / 'rep' / 'manual' / 'replay.json')
    lines = gaitopt.view([str(tmp_path / 'rep' / 'best')], html=str(tmp_path / 'v.html'))
    assert len(lines) == 1 and lines[0].startswith('wrote ' + str(tmp_path / 'v.html'))
    assert 'THREE' in open(tmp_path / 'v.html', encoding='utf-8').read()


def test_a_sphere_campaign_gets_a_report_without_a_walk(tmp_path):
    sphere = str(tmp_path / 's')
    gaitopt.compare(['random', 'cmaes'], gaitopt.TestProblem('sphere', dim=2), 8, 2, sphere)
    report = gaitopt.report(sphere, controls=['random'])
    page = open(report['page'], encoding='utf-8').read()
    assert not report['walk'] and '<div id="gaitopt-viewer">' not in page
    assert 'random against each other optimizer' in page
    assert not os.path.exists(os.path.join(sphere, 'report', 'best'))


def test_refusals_name_the_value_and_write_nothing(tmp_path):
    with pytest.raises(ValueError, match='is not a gaitopt folder'):
        gaitopt.plot(str(tmp_path))
    sphere = str(tmp_path / 's')
    gaitopt.compare(['random'], gaitopt.TestProblem('sphere', dim=2), 6, 1, sphere)
    with pytest.raises(ValueError, match="control 'cmaes' has no runs in this campaign"):
        gaitopt.report(sphere, controls=['cmaes'])
    assert not os.path.exists(os.path.join(sphere, 'report'))
    with pytest.raises(ValueError, match='view needs html, video or gif'):
        gaitopt.view([sphere])
    with pytest.raises(ValueError, match='fps 90 is invalid: expected \\(0, 60\\]'):
        gaitopt.view([sphere], html=str(tmp_path / 'x.html'), fps=90)
    assert not os.path.exists(tmp_path / 'x.html')
