format: anisogran-model-parameters
format_version: 1
tool: fit
tool_version: 0.1.0
command_line: build/bin/fit --compression results/n4000/compress/w3/unloading.h5 --moduli results/n4000/path/w3/nu0.691.h5 results/n4000/path/w3/nu0.706.h5 results/n4000/path/w3/nu0.75.h5 results/n4000/path/w3/nu0.781.h5 results/n4000/path/w3/nu0.812.h5 --shear results/n4000/shear/w3/nu0.691/series.h5 results/n4000/shear/w3/nu0.706/series.h5 results/n4000/shear/w3/nu0.75/series.h5 results/n4000/shear/w3/nu0.781/series.h5 results/n4000/shear/w3/nu0.812/series.h5 --plateau-strain-from 0.2 --scene config/scenes/paper.yaml --out results/n4000/fit/params.yaml --out-h5 results/n4000/fit/params.h5 --table results/n4000/fit/table
created: 2026-12-24T05:57:04Z
parent_sha256:
  config/scenes/paper.yaml: d2274005782d74094d1fd92fc8e9964b61bba18487a542d63746b550bf25327a
  results/n4000/compress/w3/unloading.h5: 86cc360eb93118c784290265ce5c21744af7ccc445545d16e59ba13d4c85abb2
  results/n4000/path/w3/nu0.691.h5: 5ccadceb61fa34f6ffeaf8abef5898537b0058c2bbc9a0c39be9045b59344f8a
  results/n4000/path/w3/nu0.706.h5: b707552b5dcaba5bae3290f6418c254c5797fad26fe804c77f644c7622ff3983
  results/n4000/path/w3/nu0.75.h5: 88b36e801d49aff5989c6b75a09bca09af3e51102bb41a193ecaf6f430612359
  results/n4000/path/w3/nu0.781.h5: 8e59eb064ca49ea61fffb86a4b754597b3bd319015962bcef4eeca477d2eee93
  results/n4000/path/w3/nu0.812.h5: 1e4d55a117e931c874c883c8033e2a2574dac09275c4530ddba960a8260e64b9
  results/n4000/shear/w3/nu0.691/series.h5: 042f7da62c15242df65000bef3de4fdbbda03dced40118614f74be8cf6e183ff
  results/n4000/shear/w3/nu0.706/series.h5: e2ece346e0c7dbe1d175124658ae9afd63db404b5dda4ec416aa891f93ed5a5b
  results/n4000/shear/w3/nu0.75/series.h5: bbed0f6d1af70c1c0881303e354c3b376c54e740c86899ff21f205965e4b666a
  results/n4000/shear/w3/nu0.781/series.h5: ef413ef09b6519f1f8ffa5d224000cc5b1458af5bec20f785b2c62af2bf840d6
  results/n4000/shear/w3/nu0.812/series.h5: 766dfd9cd56f61064a3e12b46e8bdce2aecb13f3976d074837d788bddbcfe327
calibration: paper
model:
  compression:
    nu_c: 0.6646189433049543
    C0: 5.8533231089988789
    C1: 8.1036062684708305
    alpha: 0.54237256599134553
    phi_c: 0.1137221259062537
    phi_v: 13.824831845272307
    g3: 1.22
  bulk_modulus:
    p0: 0.041213580190927919
    gamma_p: 0.10925703427320195
    nu_c: 0.65800000000000003
    g3: 1.22
    pressure_exponent: 1
  a_I: 1.0249203768982804
  a_II: 1.1620697918701692
  shear_modulus:
    ratio_max: 0.56008135901422218
    fabric_min: 4.1644545804433983
    fabric_scale: 2.4300743098257702
    g_I: 169.6653892062505
  shear_evolution:
    - volume_fraction: 0.69100000000000017
      s_dev_max: 0.16810280738197012
      F_dev_max: 0.12810942783995272
      beta_F: 46.119419600882161
    - volume_fraction: 0.70599999999999996
      s_dev_max: 0.13825301347223934
      F_dev_max: 0.10421703815021675
      beta_F: 56.674813369980122
    - volume_fraction: 0.75
      s_dev_max: 0.12709272486692216
      F_dev_max: 0.073193549888680987
      beta_F: 67.471995918836853
    - volume_fraction: 0.78099999999999992
      s_dev_max: 0.11523287925500411
      F_dev_max: 0.066655701487301489
      beta_F: 27.179521700753579
    - volume_fraction: 0.81200000000000006
      s_dev_max: 0.096502313359059289
      F_dev_max: 0.048955308758801282
      beta_F: 14.651941476478454
  s_dev_max_vs_nu:
    at_jamming: 0.18192946802311921
    decay: 2.6302693005846884
    nu_c: 0.65800000000000003
  F_dev_max_vs_nu:
    at_jamming: 0.15856045271657834
    decay: 5.0652889525493903
    nu_c: 0.65800000000000003
  beta_F_vs_nu:
    at_jamming: 70.236943678117683
    decay: 3.8894205312945038
    nu_c: 0.65800000000000003
calibrations:
  paper:
    model:
      compression:
        nu_c: 0.6646189433049543
        C0: 5.8533231089988789
        C1: 8.1036062684708305
        alpha: 0.54237256599134553
        phi_c: 0.1137221259062537
        phi_v: 13.824831845272307
        g3: 1.22
      bulk_modulus:
        p0: 0.041213580190927919
        gamma_p: 0.10925703427320195
        nu_c: 0.65800000000000003
        g3: 1.22
        pressure_exponent: 1
      a_I: 1.0249203768982804
      a_II: 1.1620697918701692
      shear_modulus:
        ratio_max: 0.56008135901422218
        fabric_min: 4.1644545804433983
        fabric_scale: 2.4300743098257702
        g_I: 169.6653892062505
      shear_evolution:
        - volume_fraction: 0.69100000000000017
          s_dev_max: 0.16810280738197012
          F_dev_max: 0.12810942783995272
          beta_F: 46.119419600882161
        - volume_fraction: 0.70599999999999996
          s_dev_max: 0.13825301347223934
          F_dev_max: 0.10421703815021675
          beta_F: 56.674813369980122
        - volume_fraction: 0.75
          s_dev_max: 0.12709272486692216
          F_dev_max: 0.073193549888680987
          beta_F: 67.471995918836853
        - volume_fraction: 0.78099999999999992
          s_dev_max: 0.11523287925500411
          F_dev_max: 0.066655701487301489
          beta_F: 27.179521700753579
        - volume_fraction: 0.81200000000000006
          s_dev_max: 0.096502313359059289
          F_dev_max: 0.048955308758801282
          beta_F: 14.651941476478454
      s_dev_max_vs_nu:
        at_jamming: 0.18192946802311921
        decay: 2.6302693005846884
        nu_c: 0.65800000000000003
      F_dev_max_vs_nu:
        at_jamming: 0.15856045271657834
        decay: 5.0652889525493903
        nu_c: 0.65800000000000003
      beta_F_vs_nu:
        at_jamming: 70.236943678117683
        decay: 3.8894205312945038
        nu_c: 0.65800000000000003
    row_selections:
      - relation: compression branch
        source: results/n4000/compress/w3/unloading.h5
        used: 173
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 29
          "not in equilibrium: E_kin/E_el > 0.01": 7
    shear_curves:
      - volume_fraction: 0.69100000000000017
        series: 1
        s_dev:
          peak: 0.2076231657425627
          peak_strain: 0.129988635349367
          plateau: 0.14741077985699966
          plateau_standard_error: 0.00099842908091997114
        F_dev:
          peak: 0.14351747178579571
          peak_strain: 0.085366773877531513
          plateau: 0.11249218109668796
          plateau_standard_error: 0.00091816401936166392
      - volume_fraction: 0.70599999999999996
        series: 1
        s_dev:
          peak: 0.16829375794623702
          peak_strain: 0.18968024665118569
          plateau: 0.13189638039945117
          plateau_standard_error: 0.00100507850287496
        F_dev:
          peak: 0.13104261254621158
          peak_strain: 0.1914301260059646
          plateau: 0.10086584453095593
          plateau_standard_error: 0.00078008008971854254
      - volume_fraction: 0.75
        series: 1
        s_dev:
          peak: 0.16209741552113338
          peak_strain: 0.2607307969358269
          plateau: 0.12363424835022181
          plateau_standard_error: 0.001049473577161204
        F_dev:
          peak: 0.10750170243990465
          peak_strain: 0.25985585725843741
          plateau: 0.076179045362794545
          plateau_standard_error: 0.00096874511011351219
      - volume_fraction: 0.78099999999999992
        series: 1
        s_dev:
          peak: 0.14412057450125335
          peak_strain: 0.26296736492322026
          plateau: 0.11623196300066488
          plateau_standard_error: 0.00089631843199637867
        F_dev:
          peak: 0.084380522210967993
          peak_strain: 0.26384230460060976
          plateau: 0.063907320154744832
          plateau_standard_error: 0.00056210726585004332
      - volume_fraction: 0.81200000000000006
        series: 1
        s_dev:
          peak: 0.12909358871914253
          peak_strain: 0.16086131381206847
          plateau: 0.10370490673136504
          plateau_standard_error: 0.00067003390861469499
        F_dev:
          peak: 0.066196693644012733
          peak_strain: 0.25622961449746556
          plateau: 0.047827446131434262
          plateau_standard_error: 0.00062262654337461596
  ours:
    model:
      compression:
        nu_c: 0.66461894330458693
        C0: 5.8533231089779303
        C1: 8.103606268500009
        alpha: 0.54237256599060035
        phi_c: 0.11372212594269065
        phi_v: 13.824831847631033
        g3: 1.2432019134145911
      bulk_modulus:
        p0: 0.044079205541806707
        gamma_p: 0.18368754107422569
        nu_c: 0.66461894330458693
        g3: 1.2432019134145911
        pressure_exponent: 1
      a_I: 1.0249203768982804
      a_II: 1.1620697918701692
      shear_modulus:
        ratio_max: 0.54982973675555968
        fabric_min: 4.2863417165498277
        fabric_scale: 2.2239320083696885
        g_I: 171.31015323140713
      shear_evolution:
        - volume_fraction: 0.69100000000000017
          s_dev_max: 0.16810280738197012
          F_dev_max: 0.12810942783995272
          beta_F: 46.119419600882161
        - volume_fraction: 0.70599999999999996
          s_dev_max: 0.13825301347223934
          F_dev_max: 0.10421703815021675
          beta_F: 56.674813369980122
        - volume_fraction: 0.75
          s_dev_max: 0.12709272486692216
          F_dev_max: 0.073193549888680987
          beta_F: 67.471995918836853
        - volume_fraction: 0.78099999999999992
          s_dev_max: 0.11523287925500411
          F_dev_max: 0.066655701487301489
          beta_F: 27.179521700753579
        - volume_fraction: 0.81200000000000006
          s_dev_max: 0.096502313359059289
          F_dev_max: 0.048955308758801282
          beta_F: 14.651941476478454
      s_dev_max_vs_nu:
        at_jamming: 0.17717903371687144
        decay: 2.6567276798138053
        nu_c: 0.66461894330458693
      F_dev_max_vs_nu:
        at_jamming: 0.15068374709058202
        decay: 5.1162416280368221
        nu_c: 0.66461894330458693
      beta_F_vs_nu:
        at_jamming: 67.542028009116564
        decay: 3.9285449686318104
        nu_c: 0.66461894330458693
    row_selections:
      - relation: compression branch
        source: results/n4000/compress/w3/unloading.h5
        used: 173
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 29
          "not in equilibrium: E_kin/E_el > 0.01": 7
    shear_curves:
      - volume_fraction: 0.69100000000000017
        series: 1
        s_dev:
          peak: 0.2076231657425627
          peak_strain: 0.129988635349367
          plateau: 0.14741077985699966
          plateau_standard_error: 0.00099842908091997114
        F_dev:
          peak: 0.14351747178579571
          peak_strain: 0.085366773877531513
          plateau: 0.11249218109668796
          plateau_standard_error: 0.00091816401936166392
      - volume_fraction: 0.70599999999999996
        series: 1
        s_dev:
          peak: 0.16829375794623702
          peak_strain: 0.18968024665118569
          plateau: 0.13189638039945117
          plateau_standard_error: 0.00100507850287496
        F_dev:
          peak: 0.13104261254621158
          peak_strain: 0.1914301260059646
          plateau: 0.10086584453095593
          plateau_standard_error: 0.00078008008971854254
      - volume_fraction: 0.75
        series: 1
        s_dev:
          peak: 0.16209741552113338
          peak_strain: 0.2607307969358269
          plateau: 0.12363424835022181
          plateau_standard_error: 0.001049473577161204
        F_dev:
          peak: 0.10750170243990465
          peak_strain: 0.25985585725843741
          plateau: 0.076179045362794545
          plateau_standard_error: 0.00096874511011351219
      - volume_fraction: 0.78099999999999992
        series: 1
        s_dev:
          peak: 0.14412057450125335
          peak_strain: 0.26296736492322026
          plateau: 0.11623196300066488
          plateau_standard_error: 0.00089631843199637867
        F_dev:
          peak: 0.084380522210967993
          peak_strain: 0.26384230460060976
          plateau: 0.063907320154744832
          plateau_standard_error: 0.00056210726585004332
      - volume_fraction: 0.81200000000000006
        series: 1
        s_dev:
          peak: 0.12909358871914253
          peak_strain: 0.16086131381206847
          plateau: 0.10370490673136504
          plateau_standard_error: 0.00067003390861469499
        F_dev:
          peak: 0.066196693644012733
          peak_strain: 0.25622961449746556
          plateau: 0.047827446131434262
          plateau_standard_error: 0.00062262654337461596
  free:
    model:
      compression:
        nu_c: 0.66461894330458693
        C0: 5.8533231089779303
        C1: 8.103606268500009
        alpha: 0.54237256599060035
        phi_c: 0.11372212594269065
        phi_v: 13.824831847631033
        g3: 1.2432019134145911
      bulk_modulus:
        p0: 0.044858510489515835
        gamma_p: 0.21134427676007547
        nu_c: 0.66708534404780262
        g3: 1.2432019134145911
        pressure_exponent: 1
      a_I: 0.95774971991023561
      a_II: 1.0892197478615278
      shear_modulus:
        ratio_max: 0.48535254190489313
        fabric_min: 5.4432346949609567
        fabric_scale: 0.73065028838780199
        g_I: 172.35251433316375
      shear_evolution:
        - volume_fraction: 0.69100000000000017
          s_dev_max: 0.15508611085259685
          F_dev_max: 0.1148132661617632
          beta_F: 68.431665742532715
        - volume_fraction: 0.70599999999999996
          s_dev_max: 0.13586250665347346
          F_dev_max: 0.10436352283402055
          beta_F: 56.702909101657916
        - volume_fraction: 0.75
          s_dev_max: 0.12221466611411695
          F_dev_max: 0.074643324405063091
          beta_F: 62.435115862934346
        - volume_fraction: 0.78099999999999992
          s_dev_max: 0.11446059921737328
          F_dev_max: 0.066655701487301489
          beta_F: 27.179521700753579
        - volume_fraction: 0.81200000000000006
          s_dev_max: 0.10308216449912205
          F_dev_max: 0.048955308758801282
          beta_F: 14.651941476478454
      s_dev_max_vs_nu:
        at_jamming: 0.16073386139079035
        decay: 2.080122967392994
        nu_c: 0.66708534404780262
      F_dev_max_vs_nu:
        at_jamming: 0.13497879612549654
        decay: 4.4940505832614637
        nu_c: 0.66708534404780262
      beta_F_vs_nu:
        at_jamming: 86.207163441831426
        decay: 5.7334923068171904
        nu_c: 0.66708534404780262
    row_selections:
      - relation: compression branch
        source: results/n4000/compress/w3/unloading.h5
        used: 173
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 29
          "not in equilibrium: E_kin/E_el > 0.01": 7
fits:
  - calibration: paper
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/n4000/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 985.83389545624914
    iterations: 6
    parameters:
      p0:
        value: 0.041243884622278765
        standard_error: 4.0382346012456101e-05
        n_points: 519
        dof: 511
        r_squared: 0.99998459982981258
        reduced_chi2: 1.7203537001742473
        flag: ok
      gamma_p:
        value: 0.034770839443391453
        standard_error: 0.0063220358902079683
        n_points: 519
        dof: 511
        r_squared: 0.99998459982981258
        reduced_chi2: 1.7203537001742473
        flag: ok
      nu_c:
        value: 0.6646189433049543
        standard_error: 1.1832998169861679e-05
        n_points: 519
        dof: 511
        r_squared: 0.99998459982981258
        reduced_chi2: 1.7203537001742473
        flag: ok
      C0:
        value: 5.8533231089988789
        standard_error: 0.017121869173499633
        n_points: 519
        dof: 511
        r_squared: 0.99998459982981258
        reduced_chi2: 1.7203537001742473
        flag: ok
      C1:
        value: 8.1036062684708305
        standard_error: 0.031007128734522618
        n_points: 519
        dof: 511
        r_squared: 0.99998459982981258
        reduced_chi2: 1.7203537001742473
        flag: ok
      alpha:
        value: 0.54237256599134553
        standard_error: 0.0048168638378712405
        n_points: 519
        dof: 511
        r_squared: 0.99998459982981258
        reduced_chi2: 1.7203537001742473
        flag: ok
      phi_c:
        value: 0.1137221259062537
        standard_error: 0.0027585926920784373
        n_points: 519
        dof: 511
        r_squared: 0.99998459982981258
        reduced_chi2: 1.7203537001742473
        flag: ok
      phi_v:
        value: 13.824831845272307
        standard_error: 0.18203353756909221
        n_points: 519
        dof: 511
        r_squared: 0.99998459982981258
        reduced_chi2: 1.7203537001742473
        flag: ok
  - calibration: paper
    name: bulk_modulus
    equation: Eq. (B), nu_c = 0.658 (the paper's) and g3 = 1.22 held
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 32.475409903490977
    iterations: 1
    parameters:
      p0:
        value: 0.041213580190927919
        standard_error: 0.00015978923783852258
        n_points: 40
        dof: 38
        r_squared: 0.99852738627580218
        reduced_chi2: 2.0079857403220276e-05
        flag: ok
      gamma_p:
        value: 0.10925703427320195
        standard_error: 0.013658411722405452
        n_points: 40
        dof: 38
        r_squared: 0.99852738627580218
        reduced_chi2: 2.0079857403220276e-05
        flag: ok
  - calibration: paper
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 1.0249203768982804
        standard_error: 0.033881389583528113
        n_points: 40
        dof: 39
        r_squared: 0.71674453975881303
        reduced_chi2: 3.9878889664910501e-05
        flag: ok
  - calibration: paper
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.1620697918701692
        standard_error: 0.034311670629770696
        n_points: 40
        dof: 39
        r_squared: 0.73879523022840732
        reduced_chi2: 4.089821548755939e-05
        flag: ok
  - calibration: paper
    name: first_anisotropy_modulus_magnitude
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.95774971991023561
        standard_error: 0.033730814964112579
        n_points: 40
        dof: 39
        r_squared: 0.6802613370691033
        reduced_chi2: 4.5015276492005278e-05
        flag: ok
  - calibration: paper
    name: second_anisotropy_modulus_magnitude
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.0892197478615278
        standard_error: 0.031875495507881421
        n_points: 40
        dof: 39
        r_squared: 0.74325801940113212
        reduced_chi2: 4.0199452928892314e-05
        flag: ok
  - calibration: paper
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.16445 held (the jamming fabric)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 68.043348063073154
    iterations: 7
    parameters:
      ratio_max:
        value: 0.56008135901422218
        standard_error: 0.042121086965291266
        n_points: 40
        dof: 37
        r_squared: 0.69184898575191978
        reduced_chi2: 0.0026337581093898595
        flag: ok
      fabric_scale:
        value: 2.4300743098257702
        standard_error: 0.36388723843212251
        n_points: 40
        dof: 37
        r_squared: 0.69184898575191978
        reduced_chi2: 0.0026337581093898595
        flag: ok
      g_I:
        value: 169.6653892062505
        standard_error: 59.038952247335693
        n_points: 40
        dof: 37
        r_squared: 0.69184898575191978
        reduced_chi2: 0.0026337581093898595
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69100000000000017
    condition_number: 9.929990319324725
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.16810280738197012
        standard_error: 0.0019027027655930319
        n_points: 115
        dof: 112
        r_squared: 0.86741486822794833
        reduced_chi2: 0.00018301330852562867
        flag: ok
      s_dev_initial:
        value: 0.024441398581424825
        standard_error: 0.0062403317871717739
        n_points: 115
        dof: 112
        r_squared: 0.86741486822794833
        reduced_chi2: 0.00018301330852562867
        flag: ok
      beta_s:
        value: 70.161889993527979
        standard_error: 5.6329003670951625
        n_points: 115
        dof: 112
        r_squared: 0.86741486822794833
        reduced_chi2: 0.00018301330852562867
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69100000000000017
    condition_number: 17.912571465294501
    iterations: 5
    parameters:
      F_dev_max:
        value: 0.12810942783995272
        standard_error: 0.0015348671466721101
        n_points: 115
        dof: 112
        r_squared: 0.93076703307980746
        reduced_chi2: 6.0467446113092155e-05
        flag: ok
      F_dev_initial:
        value: 0.019225847339448807
        standard_error: 0.0031224855667589062
        n_points: 115
        dof: 112
        r_squared: 0.93076703307980746
        reduced_chi2: 6.0467446113092155e-05
        flag: ok
      beta_F:
        value: 46.119419600882161
        standard_error: 2.9209674583793768
        n_points: 115
        dof: 112
        r_squared: 0.93076703307980746
        reduced_chi2: 6.0467446113092155e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.706/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999996
    condition_number: 8.0287056942780026
    iterations: 13
    parameters:
      s_dev_max:
        value: 0.13825301347223934
        standard_error: 0.0012452486991314251
        n_points: 115
        dof: 112
        r_squared: 0.87071768806688743
        reduced_chi2: 0.00010130554915508055
        flag: ok
      s_dev_initial:
        value: 0.019475133015563337
        standard_error: 0.0052540122356657974
        n_points: 115
        dof: 112
        r_squared: 0.87071768806688743
        reduced_chi2: 0.00010130554915508055
        flag: ok
      beta_s:
        value: 92.10421355805066
        standard_error: 7.0090668918211456
        n_points: 115
        dof: 112
        r_squared: 0.87071768806688743
        reduced_chi2: 0.00010130554915508055
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.706/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999996
    condition_number: 13.144293829219185
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.10421703815021675
        standard_error: 0.0011332442641834152
        n_points: 115
        dof: 112
        r_squared: 0.90633062693405597
        reduced_chi2: 4.8459085665765454e-05
        flag: ok
      F_dev_initial:
        value: 0.017769020955028244
        standard_error: 0.0030458554728908897
        n_points: 115
        dof: 112
        r_squared: 0.90633062693405597
        reduced_chi2: 4.8459085665765454e-05
        flag: ok
      beta_F:
        value: 56.674813369980122
        standard_error: 3.9256780138477865
        n_points: 115
        dof: 112
        r_squared: 0.90633062693405597
        reduced_chi2: 4.8459085665765454e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75
    condition_number: 14.644791355785296
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.12709272486692216
        standard_error: 0.0019079003641688161
        n_points: 115
        dof: 112
        r_squared: 0.88753273131821919
        reduced_chi2: 0.000123451364885455
        flag: ok
      s_dev_initial:
        value: 0.0030221679990815697
        standard_error: 0.004840220897749486
        n_points: 115
        dof: 112
        r_squared: 0.88753273131821919
        reduced_chi2: 0.000123451364885455
        flag: ok
      beta_s:
        value: 53.152570031914308
        standard_error: 4.1519103758901137
        n_points: 115
        dof: 112
        r_squared: 0.88753273131821919
        reduced_chi2: 0.000123451364885455
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75
    condition_number: 10.803777082303307
    iterations: 35
    parameters:
      F_dev_max:
        value: 0.073193549888680987
        standard_error: 0.0012434207642758163
        n_points: 115
        dof: 112
        r_squared: 0.70552092010606227
        reduced_chi2: 7.4821258793345119e-05
        flag: ok
      F_dev_initial:
        value: 0.016919785131615305
        standard_error: 0.004108772862493947
        n_points: 115
        dof: 112
        r_squared: 0.70552092010606227
        reduced_chi2: 7.4821258793345119e-05
        flag: ok
      beta_F:
        value: 67.471995918836853
        standard_error: 8.9716048284825352
        n_points: 115
        dof: 112
        r_squared: 0.70552092010606227
        reduced_chi2: 7.4821258793345119e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999992
    condition_number: 19.967338434484514
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.11523287925500411
        standard_error: 0.0020281249342163914
        n_points: 115
        dof: 112
        r_squared: 0.89570721447544732
        reduced_chi2: 9.2589492921848687e-05
        flag: ok
      s_dev_initial:
        value: 0.0083648078199941578
        standard_error: 0.0037907296246881086
        n_points: 115
        dof: 112
        r_squared: 0.89570721447544732
        reduced_chi2: 9.2589492921848687e-05
        flag: ok
      beta_s:
        value: 43.439473868571966
        standard_error: 3.5333766201616905
        n_points: 115
        dof: 112
        r_squared: 0.89570721447544732
        reduced_chi2: 9.2589492921848687e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: "F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the whole series: the rise did not bend, see notes)"
    data: "results/n4000/shear/w3/nu0.781/series.h5, 402 of 402 rows (the whole series: the rise did not bend, see notes)"
    volume_fraction: 0.78099999999999992
    condition_number: 8.4749830343222534
    iterations: 16
    parameters:
      F_dev_max:
        value: 0.066655701487301489
        standard_error: 0.00047535230483438474
        n_points: 402
        dof: 399
        r_squared: 0.70645545804908161
        reduced_chi2: 5.2865596514249437e-05
        flag: ok
      F_dev_initial:
        value: 0.012596503842998905
        standard_error: 0.0021920220179682667
        n_points: 402
        dof: 399
        r_squared: 0.70645545804908161
        reduced_chi2: 5.2865596514249437e-05
        flag: ok
      beta_F:
        value: 27.179521700753579
        standard_error: 1.8200185961942457
        n_points: 402
        dof: 399
        r_squared: 0.70645545804908161
        reduced_chi2: 5.2865596514249437e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81200000000000006
    condition_number: 13.595375304629766
    iterations: 9
    parameters:
      s_dev_max:
        value: 0.096502313359059289
        standard_error: 0.0010646427784418962
        n_points: 115
        dof: 112
        r_squared: 0.93313633586951261
        reduced_chi2: 4.1375453672667084e-05
        flag: ok
      s_dev_initial:
        value: 0.00072152106287926899
        standard_error: 0.0028097984144756952
        n_points: 115
        dof: 112
        r_squared: 0.93313633586951261
        reduced_chi2: 4.1375453672667084e-05
        flag: ok
      beta_s:
        value: 55.522441036915907
        standard_error: 3.220284912929281
        n_points: 115
        dof: 112
        r_squared: 0.93313633586951261
        reduced_chi2: 4.1375453672667084e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: "F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the whole series: the rise did not bend, see notes)"
    data: "results/n4000/shear/w3/nu0.812/series.h5, 402 of 402 rows (the whole series: the rise did not bend, see notes)"
    volume_fraction: 0.81200000000000006
    condition_number: 15.988152103790888
    iterations: 28
    parameters:
      F_dev_max:
        value: 0.048955308758801282
        standard_error: 0.00062038980540651129
        n_points: 402
        dof: 399
        r_squared: 0.48518889388506914
        reduced_chi2: 4.2678242218277039e-05
        flag: ok
      F_dev_initial:
        value: 0.023328223252156964
        standard_error: 0.0015507507099614898
        n_points: 402
        dof: 399
        r_squared: 0.48518889388506914
        reduced_chi2: 4.2678242218277039e-05
        flag: ok
      beta_F:
        value: 14.651941476478454
        standard_error: 1.7767696484457827
        n_points: 402
        dof: 399
        r_squared: 0.48518889388506914
        reduced_chi2: 4.2678242218277039e-05
        flag: ok
  - calibration: paper
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 14.23191346278656
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.18192946802311921
        standard_error: 0.011142692967637704
        n_points: 5
        dof: 3
        r_squared: 0.91719852044314565
        reduced_chi2: 7.9045383655861244e-05
        flag: ok
      s_dev_max_decay:
        value: 2.6302693005846884
        standard_error: 0.47038993811139923
        n_points: 5
        dof: 3
        r_squared: 0.91719852044314565
        reduced_chi2: 7.9045383655861244e-05
        flag: ok
  - calibration: paper
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 13.240155851042804
    iterations: 5
    parameters:
      F_dev_max_at_jamming:
        value: 0.15856045271657834
        standard_error: 0.0092797119487031815
        n_points: 5
        dof: 3
        r_squared: 0.97358899052208292
        reduced_chi2: 3.5213348638115363e-05
        flag: ok
      F_dev_max_decay:
        value: 5.0652889525493903
        standard_error: 0.52889187812989158
        n_points: 5
        dof: 3
        r_squared: 0.97358899052208292
        reduced_chi2: 3.5213348638115363e-05
        flag: ok
  - calibration: paper
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 13.485436850406233
    iterations: 11
    parameters:
      beta_F_at_jamming:
        value: 70.236943678117683
        standard_error: 26.794436345702231
        n_points: 5
        dof: 3
        r_squared: 0.40774546739356088
        reduced_chi2: 364.79427568961029
        flag: ok
      beta_F_decay:
        value: 3.8894205312945038
        standard_error: 3.1858006552397202
        n_points: 5
        dof: 3
        r_squared: 0.40774546739356088
        reduced_chi2: 364.79427568961029
        flag: ok
  - calibration: ours
    name: isotropic_fabric_scale
    equation: Eq. (Fveqn)
    data: "results/n4000/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1
    iterations: 0
    parameters:
      g3:
        value: 1.2432019134145911
        standard_error: 0.00070726374518127505
        n_points: 173
        dof: 172
        r_squared: 0.99821187515633003
        reduced_chi2: 0.0032056975321366741
        flag: ok
  - calibration: ours
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/n4000/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 985.83389585994075
    iterations: 6
    parameters:
      p0:
        value: 0.042028259243387718
        standard_error: 4.1150335984445348e-05
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      gamma_p:
        value: 0.034770839154104366
        standard_error: 0.0063220359000013592
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      nu_c:
        value: 0.66461894330458693
        standard_error: 1.1832998164312614e-05
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      C0:
        value: 5.8533231089779303
        standard_error: 0.017121869183822351
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      C1:
        value: 8.103606268500009
        standard_error: 0.03100712874456036
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      alpha:
        value: 0.54237256599060035
        standard_error: 0.0048168638404939923
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      phi_c:
        value: 0.11372212594269065
        standard_error: 0.0027585926924477209
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      phi_v:
        value: 13.824831847631033
        standard_error: 0.18203353752718207
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
  - calibration: ours
    name: bulk_modulus
    equation: Eq. (B), nu_c = 0.664619 (the compression branch's) and g3 = 1.2432 held
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 28.139362563280574
    iterations: 1
    parameters:
      p0:
        value: 0.044079205541806707
        standard_error: 0.00014737403969959789
        n_points: 40
        dof: 38
        r_squared: 0.9987477109940851
        reduced_chi2: 1.7075614774736474e-05
        flag: ok
      gamma_p:
        value: 0.18368754107422569
        standard_error: 0.012156288972102514
        n_points: 40
        dof: 38
        r_squared: 0.9987477109940851
        reduced_chi2: 1.7075614774736474e-05
        flag: ok
  - calibration: ours
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 1.0249203768982804
        standard_error: 0.033881389583528113
        n_points: 40
        dof: 39
        r_squared: 0.71674453975881303
        reduced_chi2: 3.9878889664910501e-05
        flag: ok
  - calibration: ours
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.1620697918701692
        standard_error: 0.034311670629770696
        n_points: 40
        dof: 39
        r_squared: 0.73879523022840732
        reduced_chi2: 4.089821548755939e-05
        flag: ok
  - calibration: ours
    name: first_anisotropy_modulus_magnitude
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.95774971991023561
        standard_error: 0.033730814964112579
        n_points: 40
        dof: 39
        r_squared: 0.6802613370691033
        reduced_chi2: 4.5015276492005278e-05
        flag: ok
  - calibration: ours
    name: second_anisotropy_modulus_magnitude
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.0892197478615278
        standard_error: 0.031875495507881421
        n_points: 40
        dof: 39
        r_squared: 0.74325801940113212
        reduced_chi2: 4.0199452928892314e-05
        flag: ok
  - calibration: ours
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.28634 held (the jamming fabric)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 57.778986835058568
    iterations: 6
    parameters:
      ratio_max:
        value: 0.54982973675555968
        standard_error: 0.038103402599835981
        n_points: 40
        dof: 37
        r_squared: 0.69860471484697018
        reduced_chi2: 0.0025760170815618427
        flag: ok
      fabric_scale:
        value: 2.2239320083696885
        standard_error: 0.31372001634762436
        n_points: 40
        dof: 37
        r_squared: 0.69860471484697018
        reduced_chi2: 0.0025760170815618427
        flag: ok
      g_I:
        value: 171.31015323140713
        standard_error: 58.416403672132226
        n_points: 40
        dof: 37
        r_squared: 0.69860471484697018
        reduced_chi2: 0.0025760170815618427
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69100000000000017
    condition_number: 9.929990319324725
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.16810280738197012
        standard_error: 0.0019027027655930319
        n_points: 115
        dof: 112
        r_squared: 0.86741486822794833
        reduced_chi2: 0.00018301330852562867
        flag: ok
      s_dev_initial:
        value: 0.024441398581424825
        standard_error: 0.0062403317871717739
        n_points: 115
        dof: 112
        r_squared: 0.86741486822794833
        reduced_chi2: 0.00018301330852562867
        flag: ok
      beta_s:
        value: 70.161889993527979
        standard_error: 5.6329003670951625
        n_points: 115
        dof: 112
        r_squared: 0.86741486822794833
        reduced_chi2: 0.00018301330852562867
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69100000000000017
    condition_number: 17.912571465294501
    iterations: 5
    parameters:
      F_dev_max:
        value: 0.12810942783995272
        standard_error: 0.0015348671466721101
        n_points: 115
        dof: 112
        r_squared: 0.93076703307980746
        reduced_chi2: 6.0467446113092155e-05
        flag: ok
      F_dev_initial:
        value: 0.019225847339448807
        standard_error: 0.0031224855667589062
        n_points: 115
        dof: 112
        r_squared: 0.93076703307980746
        reduced_chi2: 6.0467446113092155e-05
        flag: ok
      beta_F:
        value: 46.119419600882161
        standard_error: 2.9209674583793768
        n_points: 115
        dof: 112
        r_squared: 0.93076703307980746
        reduced_chi2: 6.0467446113092155e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.706/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999996
    condition_number: 8.0287056942780026
    iterations: 13
    parameters:
      s_dev_max:
        value: 0.13825301347223934
        standard_error: 0.0012452486991314251
        n_points: 115
        dof: 112
        r_squared: 0.87071768806688743
        reduced_chi2: 0.00010130554915508055
        flag: ok
      s_dev_initial:
        value: 0.019475133015563337
        standard_error: 0.0052540122356657974
        n_points: 115
        dof: 112
        r_squared: 0.87071768806688743
        reduced_chi2: 0.00010130554915508055
        flag: ok
      beta_s:
        value: 92.10421355805066
        standard_error: 7.0090668918211456
        n_points: 115
        dof: 112
        r_squared: 0.87071768806688743
        reduced_chi2: 0.00010130554915508055
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.706/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999996
    condition_number: 13.144293829219185
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.10421703815021675
        standard_error: 0.0011332442641834152
        n_points: 115
        dof: 112
        r_squared: 0.90633062693405597
        reduced_chi2: 4.8459085665765454e-05
        flag: ok
      F_dev_initial:
        value: 0.017769020955028244
        standard_error: 0.0030458554728908897
        n_points: 115
        dof: 112
        r_squared: 0.90633062693405597
        reduced_chi2: 4.8459085665765454e-05
        flag: ok
      beta_F:
        value: 56.674813369980122
        standard_error: 3.9256780138477865
        n_points: 115
        dof: 112
        r_squared: 0.90633062693405597
        reduced_chi2: 4.8459085665765454e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75
    condition_number: 14.644791355785296
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.12709272486692216
        standard_error: 0.0019079003641688161
        n_points: 115
        dof: 112
        r_squared: 0.88753273131821919
        reduced_chi2: 0.000123451364885455
        flag: ok
      s_dev_initial:
        value: 0.0030221679990815697
        standard_error: 0.004840220897749486
        n_points: 115
        dof: 112
        r_squared: 0.88753273131821919
        reduced_chi2: 0.000123451364885455
        flag: ok
      beta_s:
        value: 53.152570031914308
        standard_error: 4.1519103758901137
        n_points: 115
        dof: 112
        r_squared: 0.88753273131821919
        reduced_chi2: 0.000123451364885455
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75
    condition_number: 10.803777082303307
    iterations: 35
    parameters:
      F_dev_max:
        value: 0.073193549888680987
        standard_error: 0.0012434207642758163
        n_points: 115
        dof: 112
        r_squared: 0.70552092010606227
        reduced_chi2: 7.4821258793345119e-05
        flag: ok
      F_dev_initial:
        value: 0.016919785131615305
        standard_error: 0.004108772862493947
        n_points: 115
        dof: 112
        r_squared: 0.70552092010606227
        reduced_chi2: 7.4821258793345119e-05
        flag: ok
      beta_F:
        value: 67.471995918836853
        standard_error: 8.9716048284825352
        n_points: 115
        dof: 112
        r_squared: 0.70552092010606227
        reduced_chi2: 7.4821258793345119e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999992
    condition_number: 19.967338434484514
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.11523287925500411
        standard_error: 0.0020281249342163914
        n_points: 115
        dof: 112
        r_squared: 0.89570721447544732
        reduced_chi2: 9.2589492921848687e-05
        flag: ok
      s_dev_initial:
        value: 0.0083648078199941578
        standard_error: 0.0037907296246881086
        n_points: 115
        dof: 112
        r_squared: 0.89570721447544732
        reduced_chi2: 9.2589492921848687e-05
        flag: ok
      beta_s:
        value: 43.439473868571966
        standard_error: 3.5333766201616905
        n_points: 115
        dof: 112
        r_squared: 0.89570721447544732
        reduced_chi2: 9.2589492921848687e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: "F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the whole series: the rise did not bend, see notes)"
    data: "results/n4000/shear/w3/nu0.781/series.h5, 402 of 402 rows (the whole series: the rise did not bend, see notes)"
    volume_fraction: 0.78099999999999992
    condition_number: 8.4749830343222534
    iterations: 16
    parameters:
      F_dev_max:
        value: 0.066655701487301489
        standard_error: 0.00047535230483438474
        n_points: 402
        dof: 399
        r_squared: 0.70645545804908161
        reduced_chi2: 5.2865596514249437e-05
        flag: ok
      F_dev_initial:
        value: 0.012596503842998905
        standard_error: 0.0021920220179682667
        n_points: 402
        dof: 399
        r_squared: 0.70645545804908161
        reduced_chi2: 5.2865596514249437e-05
        flag: ok
      beta_F:
        value: 27.179521700753579
        standard_error: 1.8200185961942457
        n_points: 402
        dof: 399
        r_squared: 0.70645545804908161
        reduced_chi2: 5.2865596514249437e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/n4000/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81200000000000006
    condition_number: 13.595375304629766
    iterations: 9
    parameters:
      s_dev_max:
        value: 0.096502313359059289
        standard_error: 0.0010646427784418962
        n_points: 115
        dof: 112
        r_squared: 0.93313633586951261
        reduced_chi2: 4.1375453672667084e-05
        flag: ok
      s_dev_initial:
        value: 0.00072152106287926899
        standard_error: 0.0028097984144756952
        n_points: 115
        dof: 112
        r_squared: 0.93313633586951261
        reduced_chi2: 4.1375453672667084e-05
        flag: ok
      beta_s:
        value: 55.522441036915907
        standard_error: 3.220284912929281
        n_points: 115
        dof: 112
        r_squared: 0.93313633586951261
        reduced_chi2: 4.1375453672667084e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: "F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the whole series: the rise did not bend, see notes)"
    data: "results/n4000/shear/w3/nu0.812/series.h5, 402 of 402 rows (the whole series: the rise did not bend, see notes)"
    volume_fraction: 0.81200000000000006
    condition_number: 15.988152103790888
    iterations: 28
    parameters:
      F_dev_max:
        value: 0.048955308758801282
        standard_error: 0.00062038980540651129
        n_points: 402
        dof: 399
        r_squared: 0.48518889388506914
        reduced_chi2: 4.2678242218277039e-05
        flag: ok
      F_dev_initial:
        value: 0.023328223252156964
        standard_error: 0.0015507507099614898
        n_points: 402
        dof: 399
        r_squared: 0.48518889388506914
        reduced_chi2: 4.2678242218277039e-05
        flag: ok
      beta_F:
        value: 14.651941476478454
        standard_error: 1.7767696484457827
        n_points: 402
        dof: 399
        r_squared: 0.48518889388506914
        reduced_chi2: 4.2678242218277039e-05
        flag: ok
  - calibration: ours
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.664619
    condition_number: 12.128878207845641
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.17717903371687144
        standard_error: 0.010131970779200299
        n_points: 5
        dof: 3
        r_squared: 0.91719852044314598
        reduced_chi2: 7.9045383655860891e-05
        flag: ok
      s_dev_max_decay:
        value: 2.6567276798138053
        standard_error: 0.47512167748437734
        n_points: 5
        dof: 3
        r_squared: 0.91719852044314598
        reduced_chi2: 7.9045383655860891e-05
        flag: ok
  - calibration: ours
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.664619
    condition_number: 10.957514352361128
    iterations: 5
    parameters:
      F_dev_max_at_jamming:
        value: 0.15068374709058202
        standard_error: 0.0081399684697435071
        n_points: 5
        dof: 3
        r_squared: 0.97358899052208325
        reduced_chi2: 3.5213348638114861e-05
        flag: ok
      F_dev_max_decay:
        value: 5.1162416280368221
        standard_error: 0.5342120990162289
        n_points: 5
        dof: 3
        r_squared: 0.97358899052208325
        reduced_chi2: 3.5213348638114861e-05
        flag: ok
  - calibration: ours
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.664619
    condition_number: 11.327898266487805
    iterations: 11
    parameters:
      beta_F_at_jamming:
        value: 67.542028009116564
        standard_error: 23.925906510312512
        n_points: 5
        dof: 3
        r_squared: 0.40774546739356132
        reduced_chi2: 364.79427568961
        flag: ok
      beta_F_decay:
        value: 3.9285449686318104
        standard_error: 3.2178472187600398
        n_points: 5
        dof: 3
        r_squared: 0.40774546739356132
        reduced_chi2: 364.79427568961
        flag: ok
  - calibration: free
    name: isotropic_fabric_scale
    equation: Eq. (Fveqn)
    data: "results/n4000/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1
    iterations: 0
    parameters:
      g3:
        value: 1.2432019134145911
        standard_error: 0.00070726374518127505
        n_points: 173
        dof: 172
        r_squared: 0.99821187515633003
        reduced_chi2: 0.0032056975321366741
        flag: ok
  - calibration: free
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/n4000/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 985.83389585994075
    iterations: 6
    parameters:
      p0:
        value: 0.042028259243387718
        standard_error: 4.1150335984445348e-05
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      gamma_p:
        value: 0.034770839154104366
        standard_error: 0.0063220359000013592
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      nu_c:
        value: 0.66461894330458693
        standard_error: 1.1832998164312614e-05
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      C0:
        value: 5.8533231089779303
        standard_error: 0.017121869183822351
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      C1:
        value: 8.103606268500009
        standard_error: 0.03100712874456036
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      alpha:
        value: 0.54237256599060035
        standard_error: 0.0048168638404939923
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      phi_c:
        value: 0.11372212594269065
        standard_error: 0.0027585926924477209
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
      phi_v:
        value: 13.824831847631033
        standard_error: 0.18203353752718207
        n_points: 519
        dof: 511
        r_squared: 0.99998459982980559
        reduced_chi2: 1.7203536998362154
        flag: ok
  - calibration: free
    name: bulk_modulus
    equation: Eq. (B)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1552.8450731118321
    iterations: 4
    parameters:
      p0:
        value: 0.044858510489515835
        standard_error: 0.0010341016890914243
        n_points: 40
        dof: 37
        r_squared: 0.99876658525647843
        reduced_chi2: 1.7272801762134074e-05
        flag: ok
      gamma_p:
        value: 0.21134427676007547
        standard_error: 0.038236360956729457
        n_points: 40
        dof: 37
        r_squared: 0.99876658525647843
        reduced_chi2: 1.7272801762134074e-05
        flag: ok
      nu_c:
        value: 0.66708534404780262
        standard_error: 0.0032366057602688791
        n_points: 40
        dof: 37
        r_squared: 0.99876658525647843
        reduced_chi2: 1.7272801762134074e-05
        flag: ok
  - calibration: free
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.95774971991023561
        standard_error: 0.033730814964112579
        n_points: 40
        dof: 39
        r_squared: 0.6802613370691033
        reduced_chi2: 4.5015276492005278e-05
        flag: ok
  - calibration: free
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.0892197478615278
        standard_error: 0.031875495507881421
        n_points: 40
        dof: 39
        r_squared: 0.74325801940113212
        reduced_chi2: 4.0199452928892314e-05
        flag: ok
  - calibration: free
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB)
    data: results/n4000/path/w3/nu0.691.h5, results/n4000/path/w3/nu0.706.h5, results/n4000/path/w3/nu0.75.h5, results/n4000/path/w3/nu0.781.h5, results/n4000/path/w3/nu0.812.h5 (40 rows)
    condition_number: 79.824881571619244
    iterations: 7
    parameters:
      ratio_max:
        value: 0.48535254190489313
        standard_error: 0.019354331062205257
        n_points: 40
        dof: 36
        r_squared: 0.77204453386618777
        reduced_chi2: 0.0020024492502358914
        flag: ok
      fabric_min:
        value: 5.4432346949609567
        standard_error: 0.15547121201436179
        n_points: 40
        dof: 36
        r_squared: 0.77204453386618777
        reduced_chi2: 0.0020024492502358914
        flag: ok
      fabric_scale:
        value: 0.73065028838780199
        standard_error: 0.18401391799205757
        n_points: 40
        dof: 36
        r_squared: 0.77204453386618777
        reduced_chi2: 0.0020024492502358914
        flag: ok
      g_I:
        value: 172.35251433316375
        standard_error: 47.095799792895562
        n_points: 40
        dof: 36
        r_squared: 0.77204453386618777
        reduced_chi2: 0.0020024492502358914
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/n4000/shear/w3/nu0.691/series.h5, 402 of 402 rows
    volume_fraction: 0.69100000000000017
    condition_number: 5.4821277761424518
    iterations: 13
    parameters:
      s_dev_max:
        value: 0.15508611085259685
        standard_error: 0.0008732599057540754
        n_points: 402
        dof: 399
        r_squared: 0.53602845627042761
        reduced_chi2: 0.00026848749790695479
        flag: ok
      s_dev_initial:
        value: 0.019101606111834684
        standard_error: 0.0081958056992374358
        n_points: 402
        dof: 399
        r_squared: 0.53602845627042761
        reduced_chi2: 0.00026848749790695479
        flag: ok
      beta_s:
        value: 92.001558755953099
        standard_error: 8.6682653399282099
        n_points: 402
        dof: 399
        r_squared: 0.53602845627042761
        reduced_chi2: 0.00026848749790695479
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/n4000/shear/w3/nu0.691/series.h5, 402 of 402 rows
    volume_fraction: 0.69100000000000017
    condition_number: 5.92962364177433
    iterations: 14
    parameters:
      F_dev_max:
        value: 0.1148132661617632
        standard_error: 0.00063937441945141735
        n_points: 402
        dof: 399
        r_squared: 0.62156951086624346
        reduced_chi2: 0.00013695156038037577
        flag: ok
      F_dev_initial:
        value: 0.012080894823913842
        standard_error: 0.005209875208316346
        n_points: 402
        dof: 399
        r_squared: 0.62156951086624346
        reduced_chi2: 0.00013695156038037577
        flag: ok
      beta_F:
        value: 68.431665742532715
        standard_error: 5.3977279576048591
        n_points: 402
        dof: 399
        r_squared: 0.62156951086624346
        reduced_chi2: 0.00013695156038037577
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/n4000/shear/w3/nu0.706/series.h5, 402 of 402 rows
    volume_fraction: 0.70599999999999996
    condition_number: 5.5904901196651586
    iterations: 15
    parameters:
      s_dev_max:
        value: 0.13586250665347346
        standard_error: 0.00069025688727571285
        n_points: 402
        dof: 399
        r_squared: 0.55753676664805962
        reduced_chi2: 0.00016910834226865321
        flag: ok
      s_dev_initial:
        value: 0.018659342230384228
        standard_error: 0.006836932258312986
        n_points: 402
        dof: 399
        r_squared: 0.55753676664805962
        reduced_chi2: 0.00016910834226865321
        flag: ok
      beta_s:
        value: 97.406979119086202
        standard_error: 8.7547764060052309
        n_points: 402
        dof: 399
        r_squared: 0.55753676664805962
        reduced_chi2: 0.00016910834226865321
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/n4000/shear/w3/nu0.706/series.h5, 402 of 402 rows
    volume_fraction: 0.70599999999999996
    condition_number: 6.4043224706953685
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.10436352283402055
        standard_error: 0.00054473963796066469
        n_points: 402
        dof: 399
        r_squared: 0.65736037382798229
        reduced_chi2: 9.5339303909626919e-05
        flag: ok
      F_dev_initial:
        value: 0.017636707643445299
        standard_error: 0.0041009451896564337
        n_points: 402
        dof: 399
        r_squared: 0.65736037382798229
        reduced_chi2: 9.5339303909626919e-05
        flag: ok
      beta_F:
        value: 56.702909101657916
        standard_error: 4.133400693240679
        n_points: 402
        dof: 399
        r_squared: 0.65736037382798229
        reduced_chi2: 9.5339303909626919e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/n4000/shear/w3/nu0.75/series.h5, 402 of 402 rows
    volume_fraction: 0.75
    condition_number: 6.431378542667928
    iterations: 9
    parameters:
      s_dev_max:
        value: 0.12221466611411695
        standard_error: 0.00071547552676553129
        n_points: 402
        dof: 399
        r_squared: 0.66871916894036953
        reduced_chi2: 0.00016710471480292218
        flag: ok
      s_dev_initial:
        value: 4.5140528427703563e-05
        standard_error: 0.0056836866886574491
        n_points: 402
        dof: 399
        r_squared: 0.66871916894036953
        reduced_chi2: 0.00016710471480292218
        flag: ok
      beta_s:
        value: 60.516856660960883
        standard_error: 4.2899633854697283
        n_points: 402
        dof: 399
        r_squared: 0.66871916894036953
        reduced_chi2: 0.00016710471480292218
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/n4000/shear/w3/nu0.75/series.h5, 402 of 402 rows
    volume_fraction: 0.75
    condition_number: 6.3811839858570201
    iterations: 7
    parameters:
      F_dev_max:
        value: 0.074643324405063091
        standard_error: 0.00057225466501287247
        n_points: 402
        dof: 399
        r_squared: 0.39937366250295969
        reduced_chi2: 0.00010765992846466945
        flag: ok
      F_dev_initial:
        value: 0.017615528546821246
        standard_error: 0.0046251055967774226
        n_points: 402
        dof: 399
        r_squared: 0.39937366250295969
        reduced_chi2: 0.00010765992846466945
        flag: ok
      beta_F:
        value: 62.435115862934346
        standard_error: 7.7090130766749843
        n_points: 402
        dof: 399
        r_squared: 0.39937366250295969
        reduced_chi2: 0.00010765992846466945
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/n4000/shear/w3/nu0.781/series.h5, 402 of 402 rows
    volume_fraction: 0.78099999999999992
    condition_number: 6.8091435996305636
    iterations: 7
    parameters:
      s_dev_max:
        value: 0.11446059921737328
        standard_error: 0.00059491999178274042
        n_points: 402
        dof: 399
        r_squared: 0.76500437299988489
        reduced_chi2: 0.00010507035740061272
        flag: ok
      s_dev_initial:
        value: 0.0088132375871056608
        standard_error: 0.0037786248079574388
        n_points: 402
        dof: 399
        r_squared: 0.76500437299988489
        reduced_chi2: 0.00010507035740061272
        flag: ok
      beta_s:
        value: 43.538771778621815
        standard_error: 2.4498850353315702
        n_points: 402
        dof: 399
        r_squared: 0.76500437299988489
        reduced_chi2: 0.00010507035740061272
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/n4000/shear/w3/nu0.781/series.h5, 402 of 402 rows
    volume_fraction: 0.78099999999999992
    condition_number: 8.4749830343222534
    iterations: 16
    parameters:
      F_dev_max:
        value: 0.066655701487301489
        standard_error: 0.00047535230483438474
        n_points: 402
        dof: 399
        r_squared: 0.70645545804908161
        reduced_chi2: 5.2865596514249437e-05
        flag: ok
      F_dev_initial:
        value: 0.012596503842998905
        standard_error: 0.0021920220179682667
        n_points: 402
        dof: 399
        r_squared: 0.70645545804908161
        reduced_chi2: 5.2865596514249437e-05
        flag: ok
      beta_F:
        value: 27.179521700753579
        standard_error: 1.8200185961942457
        n_points: 402
        dof: 399
        r_squared: 0.70645545804908161
        reduced_chi2: 5.2865596514249437e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/n4000/shear/w3/nu0.812/series.h5, 402 of 402 rows
    volume_fraction: 0.81200000000000006
    condition_number: 7.0722948485564805
    iterations: 7
    parameters:
      s_dev_max:
        value: 0.10308216449912205
        standard_error: 0.00052602580420294919
        n_points: 402
        dof: 399
        r_squared: 0.77795146495292478
        reduced_chi2: 8.1044508365707649e-05
        flag: ok
      s_dev_initial:
        value: 0.0072709690464053218
        standard_error: 0.0033297757499907463
        n_points: 402
        dof: 399
        r_squared: 0.77795146495292478
        reduced_chi2: 8.1044508365707649e-05
        flag: ok
      beta_s:
        value: 41.920387479638187
        standard_error: 2.2726556109111407
        n_points: 402
        dof: 399
        r_squared: 0.77795146495292478
        reduced_chi2: 8.1044508365707649e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/n4000/shear/w3/nu0.812/series.h5, 402 of 402 rows
    volume_fraction: 0.81200000000000006
    condition_number: 15.988152103790888
    iterations: 28
    parameters:
      F_dev_max:
        value: 0.048955308758801282
        standard_error: 0.00062038980540651129
        n_points: 402
        dof: 399
        r_squared: 0.48518889388506914
        reduced_chi2: 4.2678242218277039e-05
        flag: ok
      F_dev_initial:
        value: 0.023328223252156964
        standard_error: 0.0015507507099614898
        n_points: 402
        dof: 399
        r_squared: 0.48518889388506914
        reduced_chi2: 4.2678242218277039e-05
        flag: ok
      beta_F:
        value: 14.651941476478454
        standard_error: 1.7767696484457827
        n_points: 402
        dof: 399
        r_squared: 0.48518889388506914
        reduced_chi2: 4.2678242218277039e-05
        flag: ok
  - calibration: free
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.667085
    condition_number: 11.920908473510151
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.16073386139079035
        standard_error: 0.0056067745236140351
        n_points: 5
        dof: 3
        r_squared: 0.94767979870589536
        reduced_chi2: 2.818114087894347e-05
        flag: ok
      s_dev_max_decay:
        value: 2.080122967392994
        standard_error: 0.28679024738157544
        n_points: 5
        dof: 3
        r_squared: 0.94767979870589536
        reduced_chi2: 2.818114087894347e-05
        flag: ok
  - calibration: free
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.667085
    condition_number: 10.351292825129143
    iterations: 3
    parameters:
      F_dev_max_at_jamming:
        value: 0.13497879612549654
        standard_error: 0.0037010642160911498
        n_points: 5
        dof: 3
        r_squared: 0.99106763172331647
        reduced_chi2: 8.8081864958793062e-06
        flag: ok
      F_dev_max_decay:
        value: 4.4940505832614637
        standard_error: 0.26777994664154003
        n_points: 5
        dof: 3
        r_squared: 0.99106763172331647
        reduced_chi2: 8.8081864958793062e-06
        flag: ok
  - calibration: free
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.667085
    condition_number: 10.078453272034716
    iterations: 8
    parameters:
      beta_F_at_jamming:
        value: 86.207163441831426
        standard_error: 18.698815362354932
        n_points: 5
        dof: 3
        r_squared: 0.74607419778920947
        reduced_chi2: 188.30158844335767
        flag: ok
      beta_F_decay:
        value: 5.7334923068171904
        standard_error: 2.3198527385333096
        n_points: 5
        dof: 3
        r_squared: 0.74607419778920947
        reduced_chi2: 188.30158844335767
        flag: ok
notes:
  - "paper: g3 = 1.22 the paper's (section 4.3, w = 3), not fitted"
  - "paper: results/n4000/shear/w3/nu0.781/series.h5: F_dev over the rise eps_dev <= 0.1 does not determine its saturation (beta_F x window = 0.80638, flag ok); fitted over the whole series instead"
  - "paper: results/n4000/shear/w3/nu0.812/series.h5: F_dev over the rise eps_dev <= 0.1 does not determine its saturation (beta_F x window = 0.000643584, flag not_converged); fitted over the whole series instead"
  - "ours: results/n4000/shear/w3/nu0.781/series.h5: F_dev over the rise eps_dev <= 0.1 does not determine its saturation (beta_F x window = 0.80638, flag ok); fitted over the whole series instead"
  - "ours: results/n4000/shear/w3/nu0.812/series.h5: F_dev over the rise eps_dev <= 0.1 does not determine its saturation (beta_F x window = 0.000643584, flag not_converged); fitted over the whole series instead"
