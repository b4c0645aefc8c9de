format: anisogran-model-parameters
format_version: 1
tool: fit
tool_version: 0.1.0
command_line: build/bin/fit --compression results/paper_table1_seed3/compress/w3/unloading.h5 --moduli results/paper_table1_seed3/path/w3/nu0.691.h5 results/paper_table1_seed3/path/w3/nu0.706.h5 results/paper_table1_seed3/path/w3/nu0.75.h5 results/paper_table1_seed3/path/w3/nu0.781.h5 results/paper_table1_seed3/path/w3/nu0.812.h5 --shear results/paper_table1_seed3/shear/w3/nu0.691/series.h5 results/paper_table1_seed3/shear/w3/nu0.706/series.h5 results/paper_table1_seed3/shear/w3/nu0.75/series.h5 results/paper_table1_seed3/shear/w3/nu0.781/series.h5 results/paper_table1_seed3/shear/w3/nu0.812/series.h5 --plateau-strain-from 0.2 --scene config/scenes/paper.yaml --out results/paper_table1_seed3/fit/params.yaml --out-h5 results/paper_table1_seed3/fit/params.h5 --table results/paper_table1_seed3/fit/table
created: 2026-12-24T14:41:27Z
parent_sha256:
  config/scenes/paper.yaml: d2274005782d74094d1fd92fc8e9964b61bba18487a542d63746b550bf25327a
  results/paper_table1_seed3/compress/w3/unloading.h5: 79946ac80ca566719822757b7205d52188cd2ea02c6136868050f6f032dbe0b1
  results/paper_table1_seed3/path/w3/nu0.691.h5: db3fdeacfc09b56f417870088b8f2c13c2f61680e6165c1c5491bb89223852c2
  results/paper_table1_seed3/path/w3/nu0.706.h5: 411118dea30bcb33fdf6a8b52b9302f1c0568a668350bea22a048f7674fcd300
  results/paper_table1_seed3/path/w3/nu0.75.h5: 7db7d339091fde9471ae60bc5682b9e208773e60c624ae715562eba96be67527
  results/paper_table1_seed3/path/w3/nu0.781.h5: 0ec307d7da570202f6be01ae4127ee9495a7009bacc96dd65e3e4abcdd329dfb
  results/paper_table1_seed3/path/w3/nu0.812.h5: 2fab61cf828e29839111c9e21c31e4d5f032cc8075921511ba1a81bc61a859f4
  results/paper_table1_seed3/shear/w3/nu0.691/series.h5: dd7e782e1d37450141f8a5cdab382773094248aa28edfede212f34ad3407da1b
  results/paper_table1_seed3/shear/w3/nu0.706/series.h5: 3deb3a1bffc79b9c18ec61d1ae249546366f5db8fbdc742548d16e6186db0340
  results/paper_table1_seed3/shear/w3/nu0.75/series.h5: 380be809b54c3e3f60caeadfe1744c0e5002c9e1248e00f4b2028571d2f0bf14
  results/paper_table1_seed3/shear/w3/nu0.781/series.h5: eea803bfd4b7c935f46c68f235ee760eee6b4fc9bfce77e1eb2e5cae85ad0208
  results/paper_table1_seed3/shear/w3/nu0.812/series.h5: c698d8bc9775f07748de31fa157fa74bd22f1cf59c816862b60caa1a185a714f
calibration: paper
model:
  compression:
    nu_c: 0.66490443609442895
    C0: 5.8144948886545835
    C1: 8.0447274657562282
    alpha: 0.53266905879949833
    phi_c: 0.13056753608942517
    phi_v: 15.214996274820376
    g3: 1.22
  bulk_modulus:
    p0: 0.040325382506227539
    gamma_p: 0.075199407875396987
    nu_c: 0.65800000000000003
    g3: 1.22
    pressure_exponent: 1
  a_I: 1.0144669121975036
  a_II: 1.1555976109562804
  shear_modulus:
    ratio_max: 0.51544001821191365
    fabric_min: 4.0582011512548481
    fabric_scale: 1.9748941105000883
    g_I: 153.74245380360054
  shear_evolution:
    - volume_fraction: 0.69099999999999984
      s_dev_max: 0.16060872410544966
      F_dev_max: 0.11718366174943637
      beta_F: 50.708092963105791
    - volume_fraction: 0.70599999999999985
      s_dev_max: 0.15749980419969536
      F_dev_max: 0.1233193968798765
      beta_F: 28.477838789852999
    - volume_fraction: 0.74999999999999978
      s_dev_max: 0.13251049346306865
      F_dev_max: 0.093731848073862534
      beta_F: 29.039408479102413
    - volume_fraction: 0.78099999999999992
      s_dev_max: 0.12372200238242734
      F_dev_max: 0.072415101964502473
      beta_F: 20.313641395754193
    - volume_fraction: 0.81199999999999972
      s_dev_max: 0.10159917022547151
      F_dev_max: 0.039483485590161009
      beta_F: 25.444352351510624
  s_dev_max_vs_nu:
    at_jamming: 0.1840067891405581
    decay: 2.347022900012576
    nu_c: 0.65800000000000003
  F_dev_max_vs_nu:
    at_jamming: 0.16175863846008057
    decay: 4.6933145362699706
    nu_c: 0.65800000000000003
  beta_F_vs_nu:
    at_jamming: 51.991553076042358
    decay: 4.1468516989713331
    nu_c: 0.65800000000000003
calibrations:
  paper:
    model:
      compression:
        nu_c: 0.66490443609442895
        C0: 5.8144948886545835
        C1: 8.0447274657562282
        alpha: 0.53266905879949833
        phi_c: 0.13056753608942517
        phi_v: 15.214996274820376
        g3: 1.22
      bulk_modulus:
        p0: 0.040325382506227539
        gamma_p: 0.075199407875396987
        nu_c: 0.65800000000000003
        g3: 1.22
        pressure_exponent: 1
      a_I: 1.0144669121975036
      a_II: 1.1555976109562804
      shear_modulus:
        ratio_max: 0.51544001821191365
        fabric_min: 4.0582011512548481
        fabric_scale: 1.9748941105000883
        g_I: 153.74245380360054
      shear_evolution:
        - volume_fraction: 0.69099999999999984
          s_dev_max: 0.16060872410544966
          F_dev_max: 0.11718366174943637
          beta_F: 50.708092963105791
        - volume_fraction: 0.70599999999999985
          s_dev_max: 0.15749980419969536
          F_dev_max: 0.1233193968798765
          beta_F: 28.477838789852999
        - volume_fraction: 0.74999999999999978
          s_dev_max: 0.13251049346306865
          F_dev_max: 0.093731848073862534
          beta_F: 29.039408479102413
        - volume_fraction: 0.78099999999999992
          s_dev_max: 0.12372200238242734
          F_dev_max: 0.072415101964502473
          beta_F: 20.313641395754193
        - volume_fraction: 0.81199999999999972
          s_dev_max: 0.10159917022547151
          F_dev_max: 0.039483485590161009
          beta_F: 25.444352351510624
      s_dev_max_vs_nu:
        at_jamming: 0.1840067891405581
        decay: 2.347022900012576
        nu_c: 0.65800000000000003
      F_dev_max_vs_nu:
        at_jamming: 0.16175863846008057
        decay: 4.6933145362699706
        nu_c: 0.65800000000000003
      beta_F_vs_nu:
        at_jamming: 51.991553076042358
        decay: 4.1468516989713331
        nu_c: 0.65800000000000003
    row_selections:
      - relation: compression branch
        source: results/paper_table1_seed3/compress/w3/unloading.h5
        used: 170
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 30
          "not in equilibrium: E_kin/E_el > 0.01": 9
    shear_curves:
      - volume_fraction: 0.69099999999999984
        series: 1
        s_dev:
          peak: 0.17813943752396563
          peak_strain: 0.15588051271018477
          plateau: 0.13283961389412932
          plateau_standard_error: 0.00089957886333932153
        F_dev:
          peak: 0.13030987814954129
          peak_strain: 0.15588051271018477
          plateau: 0.099816475622790057
          plateau_standard_error: 0.00066310956076435796
      - volume_fraction: 0.70599999999999985
        series: 1
        s_dev:
          peak: 0.17734740453658246
          peak_strain: 0.070100704888749171
          plateau: 0.13610662345039939
          plateau_standard_error: 0.00058109891510366456
        F_dev:
          peak: 0.12606112050113497
          peak_strain: 0.071850454383267093
          plateau: 0.09775346069679558
          plateau_standard_error: 0.00034570735329869287
      - volume_fraction: 0.74999999999999978
        series: 1
        s_dev:
          peak: 0.14133621637609642
          peak_strain: 0.24417569083768234
          plateau: 0.11980936530069183
          plateau_standard_error: 0.00080537329531060221
        F_dev:
          peak: 0.092889424374763011
          peak_strain: 0.096321872444515039
          plateau: 0.073765946199434385
          plateau_standard_error: 0.00046409728604024516
      - volume_fraction: 0.78099999999999992
        series: 1
        s_dev:
          peak: 0.13755861898948413
          peak_strain: 0.32055084302939119
          plateau: 0.11258748024669508
          plateau_standard_error: 0.00078401085567061533
        F_dev:
          peak: 0.071530347652434059
          peak_strain: 0.32142571777665024
          plateau: 0.061468198211126784
          plateau_standard_error: 0.0003623228982727834
      - volume_fraction: 0.81199999999999972
        series: 1
        s_dev:
          peak: 0.13524350118030359
          peak_strain: 0.24030189920049905
          plateau: 0.11140537295180125
          plateau_standard_error: 0.00066002960772677387
        F_dev:
          peak: 0.064374819075801532
          peak_strain: 0.24380139818953503
          plateau: 0.046230514580085716
          plateau_standard_error: 0.00045147265085395121
  ours:
    model:
      compression:
        nu_c: 0.66490443609442007
        C0: 5.8144948855077185
        C1: 8.0447274617708082
        alpha: 0.53266905795986419
        phi_c: 0.13056753607765942
        phi_v: 15.214996274151057
        g3: 1.2545603198147759
      bulk_modulus:
        p0: 0.043713315271897188
        gamma_p: 0.15936356644747604
        nu_c: 0.66490443609442007
        g3: 1.2545603198147759
        pressure_exponent: 1
      a_I: 1.0144669121975036
      a_II: 1.1555976109562804
      shear_modulus:
        ratio_max: 0.50847028068137323
        fabric_min: 4.2169516629367241
        fabric_scale: 1.7887528686716789
        g_I: 155.32254673730358
      shear_evolution:
        - volume_fraction: 0.69099999999999984
          s_dev_max: 0.16060872410544966
          F_dev_max: 0.11718366174943637
          beta_F: 50.708092963105791
        - volume_fraction: 0.70599999999999985
          s_dev_max: 0.15749980419969536
          F_dev_max: 0.1233193968798765
          beta_F: 28.477838789852999
        - volume_fraction: 0.74999999999999978
          s_dev_max: 0.13251049346306865
          F_dev_max: 0.093731848073862534
          beta_F: 29.039408479102413
        - volume_fraction: 0.78099999999999992
          s_dev_max: 0.12372200238242734
          F_dev_max: 0.072415101964502473
          beta_F: 20.313641395754193
        - volume_fraction: 0.81199999999999972
          s_dev_max: 0.10159917022547151
          F_dev_max: 0.039483485590161009
          beta_F: 25.444352351510624
      s_dev_max_vs_nu:
        at_jamming: 0.1795305149158988
        decay: 2.3716503616185198
        nu_c: 0.66490443609442007
      F_dev_max_vs_nu:
        at_jamming: 0.15398544555211394
        decay: 4.7425617861819687
        nu_c: 0.66490443609442007
      beta_F_vs_nu:
        at_jamming: 49.77774937149622
        decay: 4.1903648795177961
        nu_c: 0.66490443609442007
    row_selections:
      - relation: compression branch
        source: results/paper_table1_seed3/compress/w3/unloading.h5
        used: 170
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 30
          "not in equilibrium: E_kin/E_el > 0.01": 9
    shear_curves:
      - volume_fraction: 0.69099999999999984
        series: 1
        s_dev:
          peak: 0.17813943752396563
          peak_strain: 0.15588051271018477
          plateau: 0.13283961389412932
          plateau_standard_error: 0.00089957886333932153
        F_dev:
          peak: 0.13030987814954129
          peak_strain: 0.15588051271018477
          plateau: 0.099816475622790057
          plateau_standard_error: 0.00066310956076435796
      - volume_fraction: 0.70599999999999985
        series: 1
        s_dev:
          peak: 0.17734740453658246
          peak_strain: 0.070100704888749171
          plateau: 0.13610662345039939
          plateau_standard_error: 0.00058109891510366456
        F_dev:
          peak: 0.12606112050113497
          peak_strain: 0.071850454383267093
          plateau: 0.09775346069679558
          plateau_standard_error: 0.00034570735329869287
      - volume_fraction: 0.74999999999999978
        series: 1
        s_dev:
          peak: 0.14133621637609642
          peak_strain: 0.24417569083768234
          plateau: 0.11980936530069183
          plateau_standard_error: 0.00080537329531060221
        F_dev:
          peak: 0.092889424374763011
          peak_strain: 0.096321872444515039
          plateau: 0.073765946199434385
          plateau_standard_error: 0.00046409728604024516
      - volume_fraction: 0.78099999999999992
        series: 1
        s_dev:
          peak: 0.13755861898948413
          peak_strain: 0.32055084302939119
          plateau: 0.11258748024669508
          plateau_standard_error: 0.00078401085567061533
        F_dev:
          peak: 0.071530347652434059
          peak_strain: 0.32142571777665024
          plateau: 0.061468198211126784
          plateau_standard_error: 0.0003623228982727834
      - volume_fraction: 0.81199999999999972
        series: 1
        s_dev:
          peak: 0.13524350118030359
          peak_strain: 0.24030189920049905
          plateau: 0.11140537295180125
          plateau_standard_error: 0.00066002960772677387
        F_dev:
          peak: 0.064374819075801532
          peak_strain: 0.24380139818953503
          plateau: 0.046230514580085716
          plateau_standard_error: 0.00045147265085395121
  free:
    model:
      compression:
        nu_c: 0.66490443609442007
        C0: 5.8144948855077185
        C1: 8.0447274617708082
        alpha: 0.53266905795986419
        phi_c: 0.13056753607765942
        phi_v: 15.214996274151057
        g3: 1.2545603198147759
      bulk_modulus:
        p0: 0.04511731804439658
        gamma_p: 0.21139951501393336
        nu_c: 0.6691947017325578
        g3: 1.2545603198147759
        pressure_exponent: 1
      a_I: 0.98198219701500522
      a_II: 1.1215238497863083
      shear_modulus:
        ratio_max: 0.48894861332393114
        fabric_min: 4.8096894300100503
        fabric_scale: 1.1796764257485379
        g_I: 158.47293900852793
      shear_evolution:
        - volume_fraction: 0.69099999999999984
          s_dev_max: 0.14402091956151586
          F_dev_max: 0.10652947120695924
          beta_F: 70.393750357093481
        - volume_fraction: 0.70599999999999985
          s_dev_max: 0.14204367261370288
          F_dev_max: 0.10192563293313608
          beta_F: 50.939642774310229
        - volume_fraction: 0.74999999999999978
          s_dev_max: 0.12033101345383458
          F_dev_max: 0.075187973917642426
          beta_F: 51.954522471781473
        - volume_fraction: 0.78099999999999992
          s_dev_max: 0.11147329589254663
          F_dev_max: 0.05906904948679443
          beta_F: 32.840280466599253
        - volume_fraction: 0.81199999999999972
          s_dev_max: 0.10917856802962173
          F_dev_max: 0.046238517769767458
          beta_F: 17.821066645845853
      s_dev_max_vs_nu:
        at_jamming: 0.15295140831057011
        decay: 1.7452443788834429
        nu_c: 0.6691947017325578
      F_dev_max_vs_nu:
        at_jamming: 0.12702311407806624
        decay: 4.5504565629564242
        nu_c: 0.6691947017325578
      beta_F_vs_nu:
        at_jamming: 80.545639751456463
        decay: 5.5271001919326439
        nu_c: 0.6691947017325578
    row_selections:
      - relation: compression branch
        source: results/paper_table1_seed3/compress/w3/unloading.h5
        used: 170
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 30
          "not in equilibrium: E_kin/E_el > 0.01": 9
fits:
  - calibration: paper
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/paper_table1_seed3/compress/w3/unloading.h5 (branch: unloading), 170 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 9 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1340.13600961315
    iterations: 5
    parameters:
      p0:
        value: 0.040298816993146469
        standard_error: 3.1577200909966743e-05
        n_points: 510
        dof: 502
        r_squared: 0.99998837725224565
        reduced_chi2: 2.6921682196610432
        flag: ok
      gamma_p:
        value: -0.042879357670866862
        standard_error: 0.0047947072059609398
        n_points: 510
        dof: 502
        r_squared: 0.99998837725224565
        reduced_chi2: 2.6921682196610432
        flag: ok
      nu_c:
        value: 0.66490443609442895
        standard_error: 1.1587533839449787e-05
        n_points: 510
        dof: 502
        r_squared: 0.99998837725224565
        reduced_chi2: 2.6921682196610432
        flag: ok
      C0:
        value: 5.8144948886545835
        standard_error: 0.020433387880823956
        n_points: 510
        dof: 502
        r_squared: 0.99998837725224565
        reduced_chi2: 2.6921682196610432
        flag: ok
      C1:
        value: 8.0447274657562282
        standard_error: 0.030431999486143071
        n_points: 510
        dof: 502
        r_squared: 0.99998837725224565
        reduced_chi2: 2.6921682196610432
        flag: ok
      alpha:
        value: 0.53266905879949833
        standard_error: 0.0053635139540589251
        n_points: 510
        dof: 502
        r_squared: 0.99998837725224565
        reduced_chi2: 2.6921682196610432
        flag: ok
      phi_c:
        value: 0.13056753608942517
        standard_error: 0.0030999540777318845
        n_points: 510
        dof: 502
        r_squared: 0.99998837725224565
        reduced_chi2: 2.6921682196610432
        flag: ok
      phi_v:
        value: 15.214996274820376
        standard_error: 0.17528317869309804
        n_points: 510
        dof: 502
        r_squared: 0.99998837725224565
        reduced_chi2: 2.6921682196610432
        flag: ok
  - calibration: paper
    name: bulk_modulus
    equation: Eq. (B), nu_c = 0.658 (the paper's) and g3 = 1.22 held
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 32.633976070692967
    iterations: 1
    parameters:
      p0:
        value: 0.040325382506227539
        standard_error: 0.00016186655091549767
        n_points: 40
        dof: 38
        r_squared: 0.99843267028221572
        reduced_chi2: 2.1242233891163538e-05
        flag: ok
      gamma_p:
        value: 0.075199407875396987
        standard_error: 0.014287733008451195
        n_points: 40
        dof: 38
        r_squared: 0.99843267028221572
        reduced_chi2: 2.1242233891163538e-05
        flag: ok
  - calibration: paper
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 1.0144669121975036
        standard_error: 0.027200198500938026
        n_points: 40
        dof: 39
        r_squared: 0.87760398539705387
        reduced_chi2: 2.2129726480042588e-05
        flag: ok
  - calibration: paper
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.1555976109562804
        standard_error: 0.024398923418220354
        n_points: 40
        dof: 39
        r_squared: 0.91057684037090025
        reduced_chi2: 1.7806281179966926e-05
        flag: ok
  - calibration: paper
    name: first_anisotropy_modulus_magnitude
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.98198219701500522
        standard_error: 0.028734348575681086
        n_points: 40
        dof: 39
        r_squared: 0.85497679272348415
        reduced_chi2: 2.6220820348594637e-05
        flag: ok
  - calibration: paper
    name: second_anisotropy_modulus_magnitude
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.1215238497863083
        standard_error: 0.023654887902200571
        n_points: 40
        dof: 39
        r_squared: 0.91075947106320831
        reduced_chi2: 1.7769915058787395e-05
        flag: ok
  - calibration: paper
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.0582 held (the jamming fabric)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 41.887852444229061
    iterations: 5
    parameters:
      ratio_max:
        value: 0.51544001821191365
        standard_error: 0.013131135465119414
        n_points: 40
        dof: 37
        r_squared: 0.88313558337344211
        reduced_chi2: 0.00047304169973216305
        flag: ok
      fabric_scale:
        value: 1.9748941105000883
        standard_error: 0.11861869711360666
        n_points: 40
        dof: 37
        r_squared: 0.88313558337344211
        reduced_chi2: 0.00047304169973216305
        flag: ok
      g_I:
        value: 153.74245380360054
        standard_error: 24.80387589390137
        n_points: 40
        dof: 37
        r_squared: 0.88313558337344211
        reduced_chi2: 0.00047304169973216305
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.691/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999984
    condition_number: 10.259430777124939
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.16060872410544966
        standard_error: 0.0010602511265315633
        n_points: 116
        dof: 113
        r_squared: 0.95976957824272235
        reduced_chi2: 5.2884692621828737e-05
        flag: ok
      s_dev_initial:
        value: 0.018220218902462535
        standard_error: 0.0031437181932138839
        n_points: 116
        dof: 113
        r_squared: 0.95976957824272235
        reduced_chi2: 5.2884692621828737e-05
        flag: ok
      beta_s:
        value: 65.255335704789971
        standard_error: 2.7766791904802903
        n_points: 116
        dof: 113
        r_squared: 0.95976957824272235
        reduced_chi2: 5.2884692621828737e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.691/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999984
    condition_number: 14.624297519329144
    iterations: 5
    parameters:
      F_dev_max:
        value: 0.11718366174943637
        standard_error: 0.0011937285531575352
        n_points: 116
        dof: 113
        r_squared: 0.9484164250782916
        reduced_chi2: 4.5195258279654503e-05
        flag: ok
      F_dev_initial:
        value: 0.0070589084512315574
        standard_error: 0.002688043777692199
        n_points: 116
        dof: 113
        r_squared: 0.9484164250782916
        reduced_chi2: 4.5195258279654503e-05
        flag: ok
      beta_F:
        value: 50.708092963105791
        standard_error: 2.6348410963782212
        n_points: 116
        dof: 113
        r_squared: 0.9484164250782916
        reduced_chi2: 4.5195258279654503e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.706/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999985
    condition_number: 14.334175427425997
    iterations: 5
    parameters:
      s_dev_max:
        value: 0.15749980419969536
        standard_error: 0.001503525747702143
        n_points: 116
        dof: 113
        r_squared: 0.95048742314904966
        reduced_chi2: 7.3029179867336325e-05
        flag: ok
      s_dev_initial:
        value: 0.014510104465629068
        standard_error: 0.0034133296970071491
        n_points: 116
        dof: 113
        r_squared: 0.95048742314904966
        reduced_chi2: 7.3029179867336325e-05
        flag: ok
      beta_s:
        value: 51.224460542932015
        standard_error: 2.5965965833032185
        n_points: 116
        dof: 113
        r_squared: 0.95048742314904966
        reduced_chi2: 7.3029179867336325e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.706/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999985
    condition_number: 48.466789203601607
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.1233193968798765
        standard_error: 0.0021585829562139804
        n_points: 116
        dof: 113
        r_squared: 0.95903747159706065
        reduced_chi2: 3.4068201371075908e-05
        flag: ok
      F_dev_initial:
        value: 0.018013690346213369
        standard_error: 0.0020013543219946995
        n_points: 116
        dof: 113
        r_squared: 0.95903747159706065
        reduced_chi2: 3.4068201371075908e-05
        flag: ok
      beta_F:
        value: 28.477838789852999
        standard_error: 1.7754956759937468
        n_points: 116
        dof: 113
        r_squared: 0.95903747159706065
        reduced_chi2: 3.4068201371075908e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.75/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.74999999999999978
    condition_number: 18.2365937947032
    iterations: 4
    parameters:
      s_dev_max:
        value: 0.13251049346306865
        standard_error: 0.0011748728476945873
        n_points: 116
        dof: 113
        r_squared: 0.97421375762700313
        reduced_chi2: 3.3651757578806599e-05
        flag: ok
      s_dev_initial:
        value: -0.0010272001246981926
        standard_error: 0.0022200703657636071
        n_points: 116
        dof: 113
        r_squared: 0.97421375762700313
        reduced_chi2: 3.3651757578806599e-05
        flag: ok
      beta_s:
        value: 44.530316140138467
        standard_error: 1.6987730017270688
        n_points: 116
        dof: 113
        r_squared: 0.97421375762700313
        reduced_chi2: 3.3651757578806599e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.75/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.74999999999999978
    condition_number: 46.1618856272705
    iterations: 4
    parameters:
      F_dev_max:
        value: 0.093731848073862534
        standard_error: 0.0017243414950624436
        n_points: 116
        dof: 113
        r_squared: 0.9645677696138194
        reduced_chi2: 2.3103159511928655e-05
        flag: ok
      F_dev_initial:
        value: 0.00044337170015082704
        standard_error: 0.0016523173059316836
        n_points: 116
        dof: 113
        r_squared: 0.9645677696138194
        reduced_chi2: 2.3103159511928655e-05
        flag: ok
      beta_F:
        value: 29.039408479102413
        standard_error: 1.6570055601397793
        n_points: 116
        dof: 113
        r_squared: 0.9645677696138194
        reduced_chi2: 2.3103159511928655e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999992
    condition_number: 24.935903463815944
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.12372200238242734
        standard_error: 0.0012215225271676024
        n_points: 115
        dof: 112
        r_squared: 0.97796564581918777
        reduced_chi2: 2.5332353789665289e-05
        flag: ok
      s_dev_initial:
        value: -0.0015058839537536496
        standard_error: 0.0018958945022785371
        n_points: 115
        dof: 112
        r_squared: 0.97796564581918777
        reduced_chi2: 2.5332353789665289e-05
        flag: ok
      beta_s:
        value: 38.657080912906082
        standard_error: 1.4658411101357394
        n_points: 115
        dof: 112
        r_squared: 0.97796564581918777
        reduced_chi2: 2.5332353789665289e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999992
    condition_number: 117.92964352133427
    iterations: 4
    parameters:
      F_dev_max:
        value: 0.072415101964502473
        standard_error: 0.0016518575538161406
        n_points: 115
        dof: 112
        r_squared: 0.97797522778024604
        reduced_chi2: 6.1472311369189245e-06
        flag: ok
      F_dev_initial:
        value: 0.0066108831440504015
        standard_error: 0.00080927310387993135
        n_points: 115
        dof: 112
        r_squared: 0.97797522778024604
        reduced_chi2: 6.1472311369189245e-06
        flag: ok
      beta_F:
        value: 20.313641395754193
        standard_error: 1.2010821790558286
        n_points: 115
        dof: 112
        r_squared: 0.97797522778024604
        reduced_chi2: 6.1472311369189245e-06
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81199999999999972
    condition_number: 23.673124025961808
    iterations: 10
    parameters:
      s_dev_max:
        value: 0.10159917022547151
        standard_error: 0.0017737956020682693
        n_points: 115
        dof: 112
        r_squared: 0.92675089979097092
        reduced_chi2: 5.8103644133217863e-05
        flag: ok
      s_dev_initial:
        value: -0.00074583978392845935
        standard_error: 0.0029548180872539681
        n_points: 115
        dof: 112
        r_squared: 0.92675089979097092
        reduced_chi2: 5.8103644133217863e-05
        flag: ok
      beta_s:
        value: 39.943437816370889
        standard_error: 2.7850032274943368
        n_points: 115
        dof: 112
        r_squared: 0.92675089979097092
        reduced_chi2: 5.8103644133217863e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81199999999999972
    condition_number: 66.818671385756559
    iterations: 16
    parameters:
      F_dev_max:
        value: 0.039483485590161009
        standard_error: 0.0018713032317615624
        n_points: 115
        dof: 112
        r_squared: 0.84311028028740953
        reduced_chi2: 1.7209428030917128e-05
        flag: ok
      F_dev_initial:
        value: 0.0026978206651988596
        standard_error: 0.0014355023267383707
        n_points: 115
        dof: 112
        r_squared: 0.84311028028740953
        reduced_chi2: 1.7209428030917128e-05
        flag: ok
      beta_F:
        value: 25.444352351510624
        standard_error: 3.619798840786153
        n_points: 115
        dof: 112
        r_squared: 0.84311028028740953
        reduced_chi2: 1.7209428030917128e-05
        flag: ok
  - calibration: paper
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 14.476294686608336
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.1840067891405581
        standard_error: 0.0055541969512129157
        n_points: 5
        dof: 3
        r_squared: 0.97430943749879051
        reduced_chi2: 2.0645599261472916e-05
        flag: ok
      s_dev_max_decay:
        value: 2.347022900012576
        standard_error: 0.22758223508994369
        n_points: 5
        dof: 3
        r_squared: 0.97430943749879051
        reduced_chi2: 2.0645599261472916e-05
        flag: ok
  - calibration: paper
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 13.273558301874353
    iterations: 7
    parameters:
      F_dev_max_at_jamming:
        value: 0.16175863846008057
        standard_error: 0.019813422602433423
        n_points: 5
        dof: 3
        r_squared: 0.89065343763032645
        reduced_chi2: 0.00017208295913184016
        flag: ok
      F_dev_max_decay:
        value: 4.6933145362699706
        standard_error: 1.0796853044516888
        n_points: 5
        dof: 3
        r_squared: 0.89065343763032645
        reduced_chi2: 0.00017208295913184016
        flag: ok
  - calibration: paper
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 13.39628632959904
    iterations: 7
    parameters:
      beta_F_at_jamming:
        value: 51.991553076042358
        standard_error: 12.213932778165521
        n_points: 5
        dof: 3
        r_squared: 0.60076548952459108
        reduced_chi2: 72.324113382449283
        flag: ok
      beta_F_decay:
        value: 4.1468516989713331
        standard_error: 1.9960713887664334
        n_points: 5
        dof: 3
        r_squared: 0.60076548952459108
        reduced_chi2: 72.324113382449283
        flag: ok
  - calibration: ours
    name: isotropic_fabric_scale
    equation: Eq. (Fveqn)
    data: "results/paper_table1_seed3/compress/w3/unloading.h5 (branch: unloading), 170 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 9 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1
    iterations: 0
    parameters:
      g3:
        value: 1.2545603198147759
        standard_error: 0.00071289824436749998
        n_points: 170
        dof: 169
        r_squared: 0.99816680524298251
        reduced_chi2: 0.0032261939464842747
        flag: ok
  - calibration: ours
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/paper_table1_seed3/compress/w3/unloading.h5 (branch: unloading), 170 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 9 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1340.1360133073765
    iterations: 5
    parameters:
      p0:
        value: 0.04144040715993378
        standard_error: 3.2471723987458127e-05
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      gamma_p:
        value: -0.042879357661749704
        standard_error: 0.0047947072107578734
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      nu_c:
        value: 0.66490443609442007
        standard_error: 1.1587533817787626e-05
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      C0:
        value: 5.8144948855077185
        standard_error: 0.020433387904588138
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      C1:
        value: 8.0447274617708082
        standard_error: 0.030431999324656085
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      alpha:
        value: 0.53266905795986419
        standard_error: 0.005363513943543027
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      phi_c:
        value: 0.13056753607765942
        standard_error: 0.0030999540780295826
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      phi_v:
        value: 15.214996274151057
        standard_error: 0.175283178729016
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
  - calibration: ours
    name: bulk_modulus
    equation: Eq. (B), nu_c = 0.664904 (the compression branch's) and g3 = 1.25456 held
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 28.060266649732018
    iterations: 1
    parameters:
      p0:
        value: 0.043713315271897188
        standard_error: 0.00014213632591993791
        n_points: 40
        dof: 38
        r_squared: 0.99881539832847832
        reduced_chi2: 1.6055068368065371e-05
        flag: ok
      gamma_p:
        value: 0.15936356644747604
        standard_error: 0.011935359698943009
        n_points: 40
        dof: 38
        r_squared: 0.99881539832847832
        reduced_chi2: 1.6055068368065371e-05
        flag: ok
  - calibration: ours
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 1.0144669121975036
        standard_error: 0.027200198500938026
        n_points: 40
        dof: 39
        r_squared: 0.87760398539705387
        reduced_chi2: 2.2129726480042588e-05
        flag: ok
  - calibration: ours
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.1555976109562804
        standard_error: 0.024398923418220354
        n_points: 40
        dof: 39
        r_squared: 0.91057684037090025
        reduced_chi2: 1.7806281179966926e-05
        flag: ok
  - calibration: ours
    name: first_anisotropy_modulus_magnitude
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.98198219701500522
        standard_error: 0.028734348575681086
        n_points: 40
        dof: 39
        r_squared: 0.85497679272348415
        reduced_chi2: 2.6220820348594637e-05
        flag: ok
  - calibration: ours
    name: second_anisotropy_modulus_magnitude
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.1215238497863083
        standard_error: 0.023654887902200571
        n_points: 40
        dof: 39
        r_squared: 0.91075947106320831
        reduced_chi2: 1.7769915058787395e-05
        flag: ok
  - calibration: ours
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.21695 held (the jamming fabric)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 35.71923083471907
    iterations: 5
    parameters:
      ratio_max:
        value: 0.50847028068137323
        standard_error: 0.011850044435988735
        n_points: 40
        dof: 37
        r_squared: 0.88812309225162411
        reduced_chi2: 0.00045285335031607316
        flag: ok
      fabric_scale:
        value: 1.7887528686716789
        standard_error: 0.10047085260473158
        n_points: 40
        dof: 37
        r_squared: 0.88812309225162411
        reduced_chi2: 0.00045285335031607316
        flag: ok
      g_I:
        value: 155.32254673730358
        standard_error: 24.289960958485288
        n_points: 40
        dof: 37
        r_squared: 0.88812309225162411
        reduced_chi2: 0.00045285335031607316
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.691/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999984
    condition_number: 10.259430777124939
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.16060872410544966
        standard_error: 0.0010602511265315633
        n_points: 116
        dof: 113
        r_squared: 0.95976957824272235
        reduced_chi2: 5.2884692621828737e-05
        flag: ok
      s_dev_initial:
        value: 0.018220218902462535
        standard_error: 0.0031437181932138839
        n_points: 116
        dof: 113
        r_squared: 0.95976957824272235
        reduced_chi2: 5.2884692621828737e-05
        flag: ok
      beta_s:
        value: 65.255335704789971
        standard_error: 2.7766791904802903
        n_points: 116
        dof: 113
        r_squared: 0.95976957824272235
        reduced_chi2: 5.2884692621828737e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.691/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999984
    condition_number: 14.624297519329144
    iterations: 5
    parameters:
      F_dev_max:
        value: 0.11718366174943637
        standard_error: 0.0011937285531575352
        n_points: 116
        dof: 113
        r_squared: 0.9484164250782916
        reduced_chi2: 4.5195258279654503e-05
        flag: ok
      F_dev_initial:
        value: 0.0070589084512315574
        standard_error: 0.002688043777692199
        n_points: 116
        dof: 113
        r_squared: 0.9484164250782916
        reduced_chi2: 4.5195258279654503e-05
        flag: ok
      beta_F:
        value: 50.708092963105791
        standard_error: 2.6348410963782212
        n_points: 116
        dof: 113
        r_squared: 0.9484164250782916
        reduced_chi2: 4.5195258279654503e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.706/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999985
    condition_number: 14.334175427425997
    iterations: 5
    parameters:
      s_dev_max:
        value: 0.15749980419969536
        standard_error: 0.001503525747702143
        n_points: 116
        dof: 113
        r_squared: 0.95048742314904966
        reduced_chi2: 7.3029179867336325e-05
        flag: ok
      s_dev_initial:
        value: 0.014510104465629068
        standard_error: 0.0034133296970071491
        n_points: 116
        dof: 113
        r_squared: 0.95048742314904966
        reduced_chi2: 7.3029179867336325e-05
        flag: ok
      beta_s:
        value: 51.224460542932015
        standard_error: 2.5965965833032185
        n_points: 116
        dof: 113
        r_squared: 0.95048742314904966
        reduced_chi2: 7.3029179867336325e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.706/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999985
    condition_number: 48.466789203601607
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.1233193968798765
        standard_error: 0.0021585829562139804
        n_points: 116
        dof: 113
        r_squared: 0.95903747159706065
        reduced_chi2: 3.4068201371075908e-05
        flag: ok
      F_dev_initial:
        value: 0.018013690346213369
        standard_error: 0.0020013543219946995
        n_points: 116
        dof: 113
        r_squared: 0.95903747159706065
        reduced_chi2: 3.4068201371075908e-05
        flag: ok
      beta_F:
        value: 28.477838789852999
        standard_error: 1.7754956759937468
        n_points: 116
        dof: 113
        r_squared: 0.95903747159706065
        reduced_chi2: 3.4068201371075908e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.75/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.74999999999999978
    condition_number: 18.2365937947032
    iterations: 4
    parameters:
      s_dev_max:
        value: 0.13251049346306865
        standard_error: 0.0011748728476945873
        n_points: 116
        dof: 113
        r_squared: 0.97421375762700313
        reduced_chi2: 3.3651757578806599e-05
        flag: ok
      s_dev_initial:
        value: -0.0010272001246981926
        standard_error: 0.0022200703657636071
        n_points: 116
        dof: 113
        r_squared: 0.97421375762700313
        reduced_chi2: 3.3651757578806599e-05
        flag: ok
      beta_s:
        value: 44.530316140138467
        standard_error: 1.6987730017270688
        n_points: 116
        dof: 113
        r_squared: 0.97421375762700313
        reduced_chi2: 3.3651757578806599e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.75/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.74999999999999978
    condition_number: 46.1618856272705
    iterations: 4
    parameters:
      F_dev_max:
        value: 0.093731848073862534
        standard_error: 0.0017243414950624436
        n_points: 116
        dof: 113
        r_squared: 0.9645677696138194
        reduced_chi2: 2.3103159511928655e-05
        flag: ok
      F_dev_initial:
        value: 0.00044337170015082704
        standard_error: 0.0016523173059316836
        n_points: 116
        dof: 113
        r_squared: 0.9645677696138194
        reduced_chi2: 2.3103159511928655e-05
        flag: ok
      beta_F:
        value: 29.039408479102413
        standard_error: 1.6570055601397793
        n_points: 116
        dof: 113
        r_squared: 0.9645677696138194
        reduced_chi2: 2.3103159511928655e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999992
    condition_number: 24.935903463815944
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.12372200238242734
        standard_error: 0.0012215225271676024
        n_points: 115
        dof: 112
        r_squared: 0.97796564581918777
        reduced_chi2: 2.5332353789665289e-05
        flag: ok
      s_dev_initial:
        value: -0.0015058839537536496
        standard_error: 0.0018958945022785371
        n_points: 115
        dof: 112
        r_squared: 0.97796564581918777
        reduced_chi2: 2.5332353789665289e-05
        flag: ok
      beta_s:
        value: 38.657080912906082
        standard_error: 1.4658411101357394
        n_points: 115
        dof: 112
        r_squared: 0.97796564581918777
        reduced_chi2: 2.5332353789665289e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999992
    condition_number: 117.92964352133427
    iterations: 4
    parameters:
      F_dev_max:
        value: 0.072415101964502473
        standard_error: 0.0016518575538161406
        n_points: 115
        dof: 112
        r_squared: 0.97797522778024604
        reduced_chi2: 6.1472311369189245e-06
        flag: ok
      F_dev_initial:
        value: 0.0066108831440504015
        standard_error: 0.00080927310387993135
        n_points: 115
        dof: 112
        r_squared: 0.97797522778024604
        reduced_chi2: 6.1472311369189245e-06
        flag: ok
      beta_F:
        value: 20.313641395754193
        standard_error: 1.2010821790558286
        n_points: 115
        dof: 112
        r_squared: 0.97797522778024604
        reduced_chi2: 6.1472311369189245e-06
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81199999999999972
    condition_number: 23.673124025961808
    iterations: 10
    parameters:
      s_dev_max:
        value: 0.10159917022547151
        standard_error: 0.0017737956020682693
        n_points: 115
        dof: 112
        r_squared: 0.92675089979097092
        reduced_chi2: 5.8103644133217863e-05
        flag: ok
      s_dev_initial:
        value: -0.00074583978392845935
        standard_error: 0.0029548180872539681
        n_points: 115
        dof: 112
        r_squared: 0.92675089979097092
        reduced_chi2: 5.8103644133217863e-05
        flag: ok
      beta_s:
        value: 39.943437816370889
        standard_error: 2.7850032274943368
        n_points: 115
        dof: 112
        r_squared: 0.92675089979097092
        reduced_chi2: 5.8103644133217863e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed3/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81199999999999972
    condition_number: 66.818671385756559
    iterations: 16
    parameters:
      F_dev_max:
        value: 0.039483485590161009
        standard_error: 0.0018713032317615624
        n_points: 115
        dof: 112
        r_squared: 0.84311028028740953
        reduced_chi2: 1.7209428030917128e-05
        flag: ok
      F_dev_initial:
        value: 0.0026978206651988596
        standard_error: 0.0014355023267383707
        n_points: 115
        dof: 112
        r_squared: 0.84311028028740953
        reduced_chi2: 1.7209428030917128e-05
        flag: ok
      beta_F:
        value: 25.444352351510624
        standard_error: 3.619798840786153
        n_points: 115
        dof: 112
        r_squared: 0.84311028028740953
        reduced_chi2: 1.7209428030917128e-05
        flag: ok
  - calibration: ours
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.664904
    condition_number: 12.287925771834663
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.1795305149158988
        standard_error: 0.0050501621883954377
        n_points: 5
        dof: 3
        r_squared: 0.9743094374987904
        reduced_chi2: 2.0645599261473021e-05
        flag: ok
      s_dev_max_decay:
        value: 2.3716503616185198
        standard_error: 0.22997027008755713
        n_points: 5
        dof: 3
        r_squared: 0.9743094374987904
        reduced_chi2: 2.0645599261473021e-05
        flag: ok
  - calibration: ours
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.664904
    condition_number: 10.947379985463614
    iterations: 7
    parameters:
      F_dev_max_at_jamming:
        value: 0.15398544555211394
        standard_error: 0.017384039563773278
        n_points: 5
        dof: 3
        r_squared: 0.89065343763032612
        reduced_chi2: 0.00017208295913184062
        flag: ok
      F_dev_max_decay:
        value: 4.7425617861819687
        standard_error: 1.0910145116204775
        n_points: 5
        dof: 3
        r_squared: 0.89065343763032612
        reduced_chi2: 0.00017208295913184062
        flag: ok
  - calibration: ours
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.664904
    condition_number: 11.128617735497272
    iterations: 7
    parameters:
      beta_F_at_jamming:
        value: 49.77774937149622
        standard_error: 10.809122091129575
        n_points: 5
        dof: 3
        r_squared: 0.60076548952459097
        reduced_chi2: 72.324113382449312
        flag: ok
      beta_F_decay:
        value: 4.1903648795177961
        standard_error: 2.0170162937904679
        n_points: 5
        dof: 3
        r_squared: 0.60076548952459097
        reduced_chi2: 72.324113382449312
        flag: ok
  - calibration: free
    name: isotropic_fabric_scale
    equation: Eq. (Fveqn)
    data: "results/paper_table1_seed3/compress/w3/unloading.h5 (branch: unloading), 170 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 9 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1
    iterations: 0
    parameters:
      g3:
        value: 1.2545603198147759
        standard_error: 0.00071289824436749998
        n_points: 170
        dof: 169
        r_squared: 0.99816680524298251
        reduced_chi2: 0.0032261939464842747
        flag: ok
  - calibration: free
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/paper_table1_seed3/compress/w3/unloading.h5 (branch: unloading), 170 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 9 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1340.1360133073765
    iterations: 5
    parameters:
      p0:
        value: 0.04144040715993378
        standard_error: 3.2471723987458127e-05
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      gamma_p:
        value: -0.042879357661749704
        standard_error: 0.0047947072107578734
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      nu_c:
        value: 0.66490443609442007
        standard_error: 1.1587533817787626e-05
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      C0:
        value: 5.8144948855077185
        standard_error: 0.020433387904588138
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      C1:
        value: 8.0447274617708082
        standard_error: 0.030431999324656085
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      alpha:
        value: 0.53266905795986419
        standard_error: 0.005363513943543027
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      phi_c:
        value: 0.13056753607765942
        standard_error: 0.0030999540780295826
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
      phi_v:
        value: 15.214996274151057
        standard_error: 0.175283178729016
        n_points: 510
        dof: 502
        r_squared: 0.99998837725226164
        reduced_chi2: 2.6921682209022988
        flag: ok
  - calibration: free
    name: bulk_modulus
    equation: Eq. (B)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1276.8841126994002
    iterations: 5
    parameters:
      p0:
        value: 0.04511731804439658
        standard_error: 0.00089910951499719359
        n_points: 40
        dof: 37
        r_squared: 0.99888734550861225
        reduced_chi2: 1.5487524845105252e-05
        flag: ok
      gamma_p:
        value: 0.21139951501393336
        standard_error: 0.034784199507389986
        n_points: 40
        dof: 37
        r_squared: 0.99888734550861225
        reduced_chi2: 1.5487524845105252e-05
        flag: ok
      nu_c:
        value: 0.6691947017325578
        standard_error: 0.0027106653529258649
        n_points: 40
        dof: 37
        r_squared: 0.99888734550861225
        reduced_chi2: 1.5487524845105252e-05
        flag: ok
  - calibration: free
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.98198219701500522
        standard_error: 0.028734348575681086
        n_points: 40
        dof: 39
        r_squared: 0.85497679272348415
        reduced_chi2: 2.6220820348594637e-05
        flag: ok
  - calibration: free
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.1215238497863083
        standard_error: 0.023654887902200571
        n_points: 40
        dof: 39
        r_squared: 0.91075947106320831
        reduced_chi2: 1.7769915058787395e-05
        flag: ok
  - calibration: free
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB)
    data: results/paper_table1_seed3/path/w3/nu0.691.h5, results/paper_table1_seed3/path/w3/nu0.706.h5, results/paper_table1_seed3/path/w3/nu0.75.h5, results/paper_table1_seed3/path/w3/nu0.781.h5, results/paper_table1_seed3/path/w3/nu0.812.h5 (40 rows)
    condition_number: 284.31378235939655
    iterations: 7
    parameters:
      ratio_max:
        value: 0.48894861332393114
        standard_error: 0.011886410766771079
        n_points: 40
        dof: 36
        r_squared: 0.90059752185100239
        reduced_chi2: 0.00041353623174937039
        flag: ok
      fabric_min:
        value: 4.8096894300100503
        standard_error: 0.22775200453456063
        n_points: 40
        dof: 36
        r_squared: 0.90059752185100239
        reduced_chi2: 0.00041353623174937039
        flag: ok
      fabric_scale:
        value: 1.1796764257485379
        standard_error: 0.23052698897385646
        n_points: 40
        dof: 36
        r_squared: 0.90059752185100239
        reduced_chi2: 0.00041353623174937039
        flag: ok
      g_I:
        value: 158.47293900852793
        standard_error: 22.943023038277151
        n_points: 40
        dof: 36
        r_squared: 0.90059752185100239
        reduced_chi2: 0.00041353623174937039
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.691/series.h5, 402 of 402 rows
    volume_fraction: 0.69099999999999984
    condition_number: 5.1518189215339767
    iterations: 14
    parameters:
      s_dev_max:
        value: 0.14402091956151586
        standard_error: 0.0008246906592593807
        n_points: 402
        dof: 399
        r_squared: 0.56261678601360665
        reduced_chi2: 0.00023932500679568381
        flag: ok
      s_dev_initial:
        value: 0.012216130672167265
        standard_error: 0.0073685474911378349
        n_points: 402
        dof: 399
        r_squared: 0.56261678601360665
        reduced_chi2: 0.00023932500679568381
        flag: ok
      beta_s:
        value: 91.962142682914347
        standard_error: 8.2635986048343621
        n_points: 402
        dof: 399
        r_squared: 0.56261678601360665
        reduced_chi2: 0.00023932500679568381
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.691/series.h5, 402 of 402 rows
    volume_fraction: 0.69099999999999984
    condition_number: 5.5936696183080246
    iterations: 10
    parameters:
      F_dev_max:
        value: 0.10652947120695924
        standard_error: 0.00056369661129979846
        n_points: 402
        dof: 399
        r_squared: 0.694479170681368
        reduced_chi2: 0.00010699601008243527
        flag: ok
      F_dev_initial:
        value: 0.00077982048415180737
        standard_error: 0.0044770192998499856
        n_points: 402
        dof: 399
        r_squared: 0.694479170681368
        reduced_chi2: 0.00010699601008243527
        flag: ok
      beta_F:
        value: 70.393750357093481
        standard_error: 4.7394506353213037
        n_points: 402
        dof: 399
        r_squared: 0.694479170681368
        reduced_chi2: 0.00010699601008243527
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.706/series.h5, 402 of 402 rows
    volume_fraction: 0.70599999999999985
    condition_number: 5.5144370417331361
    iterations: 13
    parameters:
      s_dev_max:
        value: 0.14204367261370288
        standard_error: 0.0005895425011708549
        n_points: 402
        dof: 399
        r_squared: 0.76874914875120348
        reduced_chi2: 0.00011757888882287555
        flag: ok
      s_dev_initial:
        value: 0.0070565250504296588
        standard_error: 0.0047129170524148004
        n_points: 402
        dof: 399
        r_squared: 0.76874914875120348
        reduced_chi2: 0.00011757888882287555
        flag: ok
      beta_s:
        value: 72.164365705563981
        standard_error: 4.0205463863635451
        n_points: 402
        dof: 399
        r_squared: 0.76874914875120348
        reduced_chi2: 0.00011757888882287555
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.706/series.h5, 402 of 402 rows
    volume_fraction: 0.70599999999999985
    condition_number: 6.1920974616710414
    iterations: 18
    parameters:
      F_dev_max:
        value: 0.10192563293313608
        standard_error: 0.00043843438910189504
        n_points: 402
        dof: 399
        r_squared: 0.79615039348228367
        reduced_chi2: 5.9970547154177255e-05
        flag: ok
      F_dev_initial:
        value: 0.010515505967115254
        standard_error: 0.0029506510917472091
        n_points: 402
        dof: 399
        r_squared: 0.79615039348228367
        reduced_chi2: 5.9970547154177255e-05
        flag: ok
      beta_F:
        value: 50.939642774310229
        standard_error: 2.6166932003626231
        n_points: 402
        dof: 399
        r_squared: 0.79615039348228367
        reduced_chi2: 5.9970547154177255e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.75/series.h5, 402 of 402 rows
    volume_fraction: 0.74999999999999978
    condition_number: 5.8490359319957212
    iterations: 11
    parameters:
      s_dev_max:
        value: 0.12033101345383458
        standard_error: 0.00049666320116049305
        n_points: 402
        dof: 399
        r_squared: 0.83506225049449945
        reduced_chi2: 8.015239569520043e-05
        flag: ok
      s_dev_initial:
        value: -0.007260831664184504
        standard_error: 0.0036138632614519093
        n_points: 402
        dof: 399
        r_squared: 0.83506225049449945
        reduced_chi2: 8.015239569520043e-05
        flag: ok
      beta_s:
        value: 59.562416410478143
        standard_error: 2.686507744032026
        n_points: 402
        dof: 399
        r_squared: 0.83506225049449945
        reduced_chi2: 8.015239569520043e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.75/series.h5, 402 of 402 rows
    volume_fraction: 0.74999999999999978
    condition_number: 6.131095760724028
    iterations: 14
    parameters:
      F_dev_max:
        value: 0.075187973917642426
        standard_error: 0.00038741534767694019
        n_points: 402
        dof: 399
        r_squared: 0.7972765003284582
        reduced_chi2: 4.7086893712683932e-05
        flag: ok
      F_dev_initial:
        value: -0.0066109528929927646
        standard_error: 0.0026288001465802117
        n_points: 402
        dof: 399
        r_squared: 0.7972765003284582
        reduced_chi2: 4.7086893712683932e-05
        flag: ok
      beta_F:
        value: 51.954522471781473
        standard_error: 2.6596381855257647
        n_points: 402
        dof: 399
        r_squared: 0.7972765003284582
        reduced_chi2: 4.7086893712683932e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.781/series.h5, 402 of 402 rows
    volume_fraction: 0.78099999999999992
    condition_number: 6.3216022540512702
    iterations: 10
    parameters:
      s_dev_max:
        value: 0.11147329589254663
        standard_error: 0.00053528620054245303
        n_points: 402
        dof: 399
        r_squared: 0.80866327664107363
        reduced_chi2: 8.9872712910892628e-05
        flag: ok
      s_dev_initial:
        value: -0.0070611691390543244
        standard_error: 0.0037154985619182864
        n_points: 402
        dof: 399
        r_squared: 0.80866327664107363
        reduced_chi2: 8.9872712910892628e-05
        flag: ok
      beta_s:
        value: 51.868453474595071
        standard_error: 2.5567798881572559
        n_points: 402
        dof: 399
        r_squared: 0.80866327664107363
        reduced_chi2: 8.9872712910892628e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.781/series.h5, 402 of 402 rows
    volume_fraction: 0.78099999999999992
    condition_number: 7.5698770024309008
    iterations: 4
    parameters:
      F_dev_max:
        value: 0.05906904948679443
        standard_error: 0.00035633747841831552
        n_points: 402
        dof: 399
        r_squared: 0.77900526851858276
        reduced_chi2: 3.3354200328880796e-05
        flag: ok
      F_dev_initial:
        value: 0.0036901677600962787
        standard_error: 0.001871746231637509
        n_points: 402
        dof: 399
        r_squared: 0.77900526851858276
        reduced_chi2: 3.3354200328880796e-05
        flag: ok
      beta_F:
        value: 32.840280466599253
        standard_error: 1.7944007227378034
        n_points: 402
        dof: 399
        r_squared: 0.77900526851858276
        reduced_chi2: 3.3354200328880796e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.812/series.h5, 402 of 402 rows
    volume_fraction: 0.81199999999999972
    condition_number: 8.029914911010291
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.10917856802962173
        standard_error: 0.0005249951783751521
        n_points: 402
        dof: 399
        r_squared: 0.86123768287998503
        reduced_chi2: 6.9114748255007043e-05
        flag: ok
      s_dev_initial:
        value: 0.0058166482847749074
        standard_error: 0.0026374030344188935
        n_points: 402
        dof: 399
        r_squared: 0.86123768287998503
        reduced_chi2: 6.9114748255007043e-05
        flag: ok
      beta_s:
        value: 30.228290400599118
        standard_error: 1.2498876716689573
        n_points: 402
        dof: 399
        r_squared: 0.86123768287998503
        reduced_chi2: 6.9114748255007043e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed3/shear/w3/nu0.812/series.h5, 402 of 402 rows
    volume_fraction: 0.81199999999999972
    condition_number: 12.2425813871891
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.046238517769767458
        standard_error: 0.00040511187853197128
        n_points: 402
        dof: 399
        r_squared: 0.80074349816636958
        reduced_chi2: 2.4996525475106068e-05
        flag: ok
      F_dev_initial:
        value: 0.0039743521668035428
        standard_error: 0.001271816165991517
        n_points: 402
        dof: 399
        r_squared: 0.80074349816636958
        reduced_chi2: 2.4996525475106068e-05
        flag: ok
      beta_F:
        value: 17.821066645845853
        standard_error: 0.98690475911415432
        n_points: 402
        dof: 399
        r_squared: 0.80074349816636958
        reduced_chi2: 2.4996525475106068e-05
        flag: ok
  - calibration: free
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.669195
    condition_number: 11.66161531373567
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.15295140831057011
        standard_error: 0.0038716624081107584
        n_points: 5
        dof: 3
        r_squared: 0.95971512718955665
        reduced_chi2: 1.4858841681026746e-05
        flag: ok
      s_dev_max_decay:
        value: 1.7452443788834429
        standard_error: 0.20850551246112251
        n_points: 5
        dof: 3
        r_squared: 0.95971512718955665
        reduced_chi2: 1.4858841681026746e-05
        flag: ok
  - calibration: free
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.669195
    condition_number: 9.7079946315028334
    iterations: 5
    parameters:
      F_dev_max_at_jamming:
        value: 0.12702311407806624
        standard_error: 0.0034786420853828823
        n_points: 5
        dof: 3
        r_squared: 0.99089535394793948
        reduced_chi2: 8.3799967752150838e-06
        flag: ok
      F_dev_max_decay:
        value: 4.5504565629564242
        standard_error: 0.27612533469698947
        n_points: 5
        dof: 3
        r_squared: 0.99089535394793948
        reduced_chi2: 8.3799967752150838e-06
        flag: ok
  - calibration: free
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.669195
    condition_number: 9.4453311652918011
    iterations: 6
    parameters:
      beta_F_at_jamming:
        value: 80.545639751456463
        standard_error: 11.556081179299248
        n_points: 5
        dof: 3
        r_squared: 0.84901453164161467
        reduced_chi2: 81.271435430720274
        flag: ok
      beta_F_decay:
        value: 5.5271001919326439
        standard_error: 1.5564840600379797
        n_points: 5
        dof: 3
        r_squared: 0.84901453164161467
        reduced_chi2: 81.271435430720274
        flag: ok
notes:
  - "paper: g3 = 1.22 the paper's (section 4.3, w = 3), not fitted"
